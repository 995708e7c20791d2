"""Lucent: a real-time render engine built on Blender's gpu module."""

from . import engine, properties, ui, ui_light_groups, ui_passes, ui_post

_MODULES = (properties, engine, ui, ui_post, ui_passes, ui_light_groups)


def register():
    for module in _MODULES:
        module.register()


def unregister():
    for module in reversed(_MODULES):
        module.unregister()
