"""The bpy-free layer: Lucent's core and twins imported without Blender (in seconds).

With LUCENT_UNIT_ONLY=1 (as .ci/run runs this layer first) importing bpy, gpu, bmesh,
mathutils or gpu_extras fails, so a planning, packing or twin module that starts to need
Blender fails here instead of silently pulling it in."""

import importlib.abc
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

BLENDER_MODULES = {"bpy", "gpu", "bmesh", "mathutils", "gpu_extras"}


class _NoBlender(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLENDER_MODULES:
            raise ImportError(f"the unit test layer must not import {name}")
        return None


if os.environ.get("LUCENT_UNIT_ONLY") == "1":
    sys.meta_path.insert(0, _NoBlender())

from devkit.load import load_lucent_core  # noqa: E402

load_lucent_core()
