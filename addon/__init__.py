"""Lucent: a real-time render engine built on Blender's gpu module."""

from . import engine, properties, ui

_MODULES = (properties, engine, ui)


def register():
    for module in _MODULES:
        module.register()


def unregister():
    for module in reversed(_MODULES):
        module.unregister()
