"""Load Lucent from this source tree into the running bpy module (no installation needed)."""

import atexit
import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = "lucent"


def _package_spec():
    return importlib.util.spec_from_file_location(
        PACKAGE,
        ROOT / "addon" / "__init__.py",
        submodule_search_locations=[str(ROOT / "addon")],
    )


def load_lucent_core():
    """The package `lucent` without running its __init__ (which registers Blender classes), so
    `lucent.core` and `lucent.reference` import without bpy: the unit tests' loader."""
    module = sys.modules.get(PACKAGE)
    if module is None:
        module = importlib.util.module_from_spec(_package_spec())
        module._lucent_registered = False
        module._lucent_stub = True
        sys.modules[PACKAGE] = module
    return module


def load_lucent(register=True):
    """Import `addon/` as the package `lucent` and register it once; returns the module."""
    module = sys.modules.get(PACKAGE)
    if module is not None and getattr(module, "_lucent_stub", False):
        _package_spec().loader.exec_module(module)  # the rest of the package, in place
        module._lucent_stub = False
    if module is None:
        spec = _package_spec()
        module = importlib.util.module_from_spec(spec)
        sys.modules[PACKAGE] = module
        spec.loader.exec_module(module)
        module._lucent_registered = False
    if register and not module._lucent_registered:
        register_until_exit(module)
    return module


def register_until_exit(module):
    """Register `module` and unregister it at exit, as Blender does for enabled add-ons
    (addon_utils.disable_all, an atexit hook): before the bpy module shuts the GPU down, so
    Lucent frees its GPU objects while that is still possible (no leaked blocks at exit).
    atexit runs the last registered hook first, so this runs before Blender's own."""
    module.register()
    module._lucent_registered = True
    atexit.register(_unregister_at_exit, module)


def _unregister_at_exit(module):
    if module._lucent_registered:
        module._lucent_registered = False
        module.unregister()
