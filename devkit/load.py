"""Load Lucent from this source tree into the running bpy module (no installation needed)."""

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = "lucent"


def load_lucent(register=True):
    """Import `addon/` as the package `lucent` and register it once; returns the module."""
    module = sys.modules.get(PACKAGE)
    if module is None:
        spec = importlib.util.spec_from_file_location(
            PACKAGE,
            ROOT / "addon" / "__init__.py",
            submodule_search_locations=[str(ROOT / "addon")],
        )
        module = importlib.util.module_from_spec(spec)
        sys.modules[PACKAGE] = module
        spec.loader.exec_module(module)
        module._lucent_registered = False
    if register and not module._lucent_registered:
        module.register()
        module._lucent_registered = True
    return module
