"""The GPU side of a pass: a GpuPass subclass executes the nodes of its `kind`; every
`*_pass.py` module under core/ defines such subclasses, which register themselves by kind,
so adding a pass is adding such a file (load_passes imports them all).

One instance per kind lives in the renderer, made the first time a frame plans such a node
(a pass no frame needs is never made) and kept while the renderer lives, so what it owns
(shaders come from the renderer's cache; batches, framebuffers, the shadow atlas) is
reused between frames. `free()` releases it, always inside a GPU context.
"""

import importlib
import pkgutil
from typing import ClassVar

PASSES: dict = {}  # kind -> GpuPass subclass; filled as pass modules are imported


class GpuPass:
    kind: ClassVar[str] = ""

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if cls.kind:
            if cls.kind in PASSES and PASSES[cls.kind].__qualname__ != cls.__qualname__:
                raise TypeError(f"two passes execute {cls.kind!r} nodes")
            PASSES[cls.kind] = cls

    def __init__(self, renderer):
        self.renderer = renderer

    def execute(self, node, ctx):
        """Run `node`; return the framebuffer drawn into (the executor waits on it when
        timing) or ctx.skip(node, reason) when there was nothing to do."""
        raise NotImplementedError

    def free(self):
        """Release the GPU objects this pass owns."""


def load_passes(core_package) -> dict:
    """Import every `*_pass` module of `core_package`; returns kind -> GpuPass subclass."""
    prefix = core_package.__name__ + "."
    for info in pkgutil.walk_packages(core_package.__path__, prefix):
        if info.name.rsplit(".", 1)[-1].endswith("_pass"):
            importlib.import_module(info.name)
    return PASSES
