"""The numerical guards of shaders/guards.glsl, parsed from that file, and safe_normalize.

The GLSL file is the single definition: every `#define LUCENT_<NAME> <number>` in it becomes
`DEFINES["LUCENT_<NAME>"]` here, so a guard changed there changes the twins too. What each
guard protects against is explained next to its definition in guards.glsl.
"""

import re
from pathlib import Path

import numpy as np

from ..core.shader_sources import shader_dir as _shader_dir
from ..core.shader_sources import shader_path

# `#define NAME NUMBER`, optionally parenthesised, with a GLSL float suffix and a trailing
# comment. Anything else (function-like macros, expressions) is not a constant and is skipped.
_DEFINE = re.compile(
    r"^[ \t]*#[ \t]*define[ \t]+(?P<name>[A-Za-z_]\w*)[ \t]+\(?[ \t]*"
    r"(?P<value>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)[fFuU]?[ \t]*\)?[ \t]*"
    r"(?:(?://|/\*).*)?$",
    re.MULTILINE,
)


def shader_dir() -> Path:
    """The `shaders/` folder (core/shader_sources.py, which imports no gpu)."""
    return _shader_dir()


def parse_defines(text: str, prefix: str = "LUCENT_") -> dict:
    """{name: number} for each numeric `#define` whose name starts with `prefix`.

    Integer literals give int, others float (as Python parses the literal, in float64).
    A name defined twice is an error: GLSL would use the last one, silently.
    """
    out = {}
    for match in _DEFINE.finditer(text):
        name, literal = match.group("name"), match.group("value")
        if not name.startswith(prefix):
            continue
        if name in out:
            raise ValueError(f"{name} is defined twice")
        is_int = re.fullmatch(r"[-+]?\d+", literal) is not None
        out[name] = int(literal) if is_int else float(literal)
    return out


def load_defines(file_name: str, prefix: str = "LUCENT_") -> dict:
    return parse_defines(shader_path(file_name).read_text(), prefix)


def _require(defines: dict, name: str, file_name: str):
    if name not in defines:
        raise KeyError(f"{name} is not #defined as a number in shaders/{file_name}")
    return defines[name]


DEFINES = load_defines("guards.glsl")
MIN_DIST_SQ = float(_require(DEFINES, "LUCENT_MIN_DIST_SQ", "guards.glsl"))
MIN_LEN_SQ = float(_require(DEFINES, "LUCENT_MIN_LEN_SQ", "guards.glsl"))
PI = float(_require(DEFINES, "LUCENT_PI", "guards.glsl"))


def safe_normalize(v) -> np.ndarray:
    """Twin of safe_normalize(vec3): v / |v|, or the zero vector when |v|^2 <= MIN_LEN_SQ."""
    v = np.asarray(v, dtype=np.float64)
    len_sq = np.sum(v * v, axis=-1, keepdims=True)
    ok = len_sq > MIN_LEN_SQ
    return np.where(ok, v / np.sqrt(np.where(ok, len_sq, 1.0)), 0.0)
