"""Finds every GPU pass: each `*_pass.py` module under core/ defines GpuPass subclasses that
register themselves by `kind` (graph/gpu_pass.py). Adding a pass is adding such a file."""

import importlib
import pkgutil

from .gpu_pass import PASSES


def load_passes(core_package) -> dict:
    """Import every `*_pass` module of `core_package`; returns kind -> GpuPass subclass."""
    prefix = core_package.__name__ + "."
    for info in pkgutil.walk_packages(core_package.__path__, prefix):
        if info.name.rsplit(".", 1)[-1].endswith("_pass"):
            importlib.import_module(info.name)
    return PASSES
