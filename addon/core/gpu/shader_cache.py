"""Compiled shaders, kept for the process: a variant compiles once (warm frames compile
nothing) and is freed with the renderer while a GPU context exists."""

import gpu

from ..errors import LucentError


class ShaderCache:
    """Compiled shaders keyed by a hashable description (a SurfaceVariant, or a pass's name
    and parameters); counts compiles for the frame stats."""

    def __init__(self):
        self._shaders = {}
        self.compiled_count = 0

    def get(self, key, build_info):
        shader = self._shaders.get(key)
        if shader is None:
            try:
                shader = gpu.shader.create_from_info(build_info())
            except Exception as exc:
                name = key[0] if isinstance(key, tuple) else getattr(key, "shader_name", str(key))
                raise LucentError(f"shader {name!r} failed to compile: {exc}") from exc
            self.compiled_count += 1
            self._shaders[key] = shader
        return shader

    def clear(self):
        self._shaders.clear()
