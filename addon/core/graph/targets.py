"""The frame's per-frame targets: textures allocated for the graph's declared targets, kept
between frames while their size and format hold, released when a graph no longer uses them
(a target no pass of this frame writes is never allocated)."""

import gpu

from ..errors import LucentError


class TargetPool:
    def __init__(self):
        self._textures = {}  # name -> (size, format, GPUTexture)
        self._framebuffers = {}  # (depth, colors) -> GPUFrameBuffer
        self._graph = None

    def prepare(self, graph):
        """Drop what this graph does not use or needs at another size or format."""
        limit = gpu.capabilities.max_texture_size_get()
        if graph.width > limit or graph.height > limit:
            raise LucentError(
                f"render size {graph.width}x{graph.height} exceeds this GPU's texture limit "
                f"of {limit} px; lower the resolution or its percentage"
            )
        self._graph = graph
        wanted = {
            name: (self._size(spec), spec.format)
            for name, spec in graph.targets.items()
            if not spec.persistent
        }
        stale = [
            name
            for name, (old_size, fmt, _tex) in self._textures.items()
            if wanted.get(name) != (old_size, fmt)
        ]
        for name in stale:
            del self._textures[name]
        if stale:
            self._framebuffers.clear()

    def _size(self, spec) -> tuple:
        return spec.size if spec.size is not None else (self._graph.width, self._graph.height)

    def texture(self, name):
        made = self._textures.get(name)
        if made is None:
            spec = self._graph.targets[name]
            size, fmt = self._size(spec), spec.format
            try:
                texture = gpu.types.GPUTexture(size, format=fmt)
            except Exception as exc:  # Blender raises a plain Exception when allocation fails
                raise LucentError(
                    f"could not allocate GPU buffers for a {size[0]}x{size[1]} render: {exc}"
                ) from exc
            made = self._textures[name] = (size, fmt, texture)
        return made[2]

    def framebuffer(self, depth=None, colors=()):
        key = (depth, tuple(colors))
        fb = self._framebuffers.get(key)
        if fb is None:
            slots = {"color_slots": tuple(self.texture(c) for c in colors)}
            if depth:
                slots["depth_slot"] = self.texture(depth)
            fb = gpu.types.GPUFrameBuffer(**slots)
            self._framebuffers[key] = fb
        return fb

    def allocated(self) -> dict:
        """name -> (width, height, format) of what is held now (the stats)."""
        return {name: (*size, fmt) for name, (size, fmt, _t) in self._textures.items()}

    def free(self):
        self._framebuffers.clear()
        self._textures.clear()
        self._graph = None
