"""GLSL sources from `shaders/`, assembled into variants and compiled once per process.

Blender's GPUShaderCreateInfo has no #include, so a variant lists its library files in
order; defines select the code a material uses, so a shader holds nothing it does not run.
"""

from pathlib import Path

import gpu

from .errors import LucentError


def shader_dir() -> Path:
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "shaders", here.parent / "shaders"):
        if candidate.is_dir():
            return candidate
    raise LucentError(f"Lucent shader folder not found next to {here}")


_source_cache: dict[str, str] = {}


def read_source(name: str) -> str:
    if name not in _source_cache:
        path = shader_dir() / name
        try:
            _source_cache[name] = path.read_text()
        except OSError as exc:
            raise LucentError(f"cannot read shader {path}: {exc}") from exc
    return _source_cache[name]


def join_sources(names) -> str:
    return "\n".join(f"/* ---- {n} ---- */\n{read_source(n)}" for n in names)


class ShaderCache:
    """Compiled variants keyed by (name, defines); counts compiles for the frame stats."""

    def __init__(self):
        self._shaders = {}
        self.compiled_count = 0

    def get(self, key, build_info):
        shader = self._shaders.get(key)
        if shader is None:
            try:
                shader = gpu.shader.create_from_info(build_info())
            except Exception as exc:
                raise LucentError(f"shader {key[0]!r} failed to compile: {exc}") from exc
            self.compiled_count += 1
            self._shaders[key] = shader
        return shader

    def clear(self):
        self._shaders.clear()
