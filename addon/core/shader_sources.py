"""GLSL sources from `shaders/` (pure Python: the twins and the probes read them too).

Blender's GPUShaderCreateInfo has no #include, so a shader lists its library files in order
(paths relative to shaders/, e.g. "lighting/diffuse.glsl") and generated code goes between them.
"""

from pathlib import Path

from .errors import LucentError


def shader_dir() -> Path:
    """shaders/ beside the package (the installed extension) or beside addon/ (the source tree)."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "shaders", here.parent / "shaders"):
        if candidate.is_dir():
            return candidate
    raise LucentError(f"Lucent shader folder not found next to {here}")


_source_cache: dict[str, str] = {}


def shader_path(name: str) -> Path:
    """shaders/<name>; a bare file name is found in its family folder (names are unique)."""
    root = shader_dir()
    path = root / name
    if path.is_file() or "/" in name:
        return path
    matches = sorted(root.rglob(name))
    if len(matches) != 1:
        raise LucentError(f"shader {name!r}: {len(matches)} files of that name in {root}")
    return matches[0]


def read_source(name: str) -> str:
    if name not in _source_cache:
        path = shader_path(name)
        try:
            _source_cache[name] = path.read_text()
        except OSError as exc:
            raise LucentError(f"cannot read shader {path}: {exc}") from exc
    return _source_cache[name]


def join_sources(names, generated: str = "", after=(), generated_after: str = "") -> str:
    """The files `names`, then generated code, then the files `after`, then more generated
    code: one stage's source."""

    def files(group):
        return "".join(f"/* ---- {n} ---- */\n{read_source(n)}\n" for n in group)

    text = files(names)
    if generated:
        text += f"/* ---- generated (addon/core/variant.py) ---- */\n{generated}\n"
    text += files(after)
    if generated_after:
        text += f"/* ---- generated (addon/core/variant.py) ---- */\n{generated_after}\n"
    return text


def light_index_function(name: str, values, missing: int) -> str:
    """GLSL `int name(int i)`: `values[i]` for each light i whose value is not `missing`, else
    `missing` (a light's light group, its slot of the shadow visibility); where the light list
    is unrolled, i is a constant and so is the answer."""
    cases = "".join(
        f"  if (i == {i}) {{\n    return {value};\n  }}\n"
        for i, value in enumerate(values)
        if value != missing
    )
    return f"int {name}(int i)\n{{\n{cases}  return {missing};\n}}\n"
