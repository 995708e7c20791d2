"""Lucent's settings stored on Blender data (scene.lucent)."""

import bpy
from bpy.props import IntProperty, PointerProperty


class LucentSceneSettings(bpy.types.PropertyGroup):
    aa_samples: IntProperty(
        name="Render Samples",
        description="Jittered sub-pixel samples averaged per pixel for final renders",
        default=8,
        min=1,
        soft_max=64,
        max=1024,
    )
    viewport_aa_samples: IntProperty(
        name="Viewport Samples",
        description="Jittered sub-pixel samples per viewport redraw",
        default=8,
        min=1,
        soft_max=32,
        max=1024,
    )


CLASSES = (LucentSceneSettings,)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.lucent = PointerProperty(type=LucentSceneSettings)


def unregister():
    del bpy.types.Scene.lucent
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
