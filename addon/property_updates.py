"""Update callbacks of Lucent's properties, in a module that imports nothing.

Blender keeps a reference to every update callback, and so to its module's globals. With
bpy 4.2 as a Python module, a callback whose globals reach the `bpy` module keeps that module
alive past interpreter shutdown, and Blender's exit code then runs after Python is gone: a
segmentation fault at exit (status 139) in any process that registered Lucent. Callbacks
defined here hold no such reference (measured: a registered FloatProperty with an update
callback defined beside `import bpy` exits 139 on bpy 4.2.23, 0 when defined here).
"""


def configured(self, _context):
    """Setting any model parameter (from the UI or a script) makes these settings the
    material's, instead of the mapping from its Principled BSDF."""
    if not self.use_lucent_settings:
        self.use_lucent_settings = True


def look_chosen(self, _context):
    """A Material Preview Look picked: its HDRI loaded now, in the UI's thread, so that a
    viewport redraw finds it (snapshot/world_look.py; imported here, not at the top, so this
    module's globals stay free of bpy)."""
    from .snapshot.world_look import preload_look

    preload_look(self)
