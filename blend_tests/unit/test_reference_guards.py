"""The guards twin (lucent.reference.guards) on its own: guards.glsl parsed into the values the
twins use, the project rule that every guard is explained, safe_normalize's closed forms.
No bpy, no GPU (blend_tests/render/test_twin_guards.py compares it with the GPU)."""

import math

import numpy as np
import pytest

from lucent.core.shader_sources import shader_path
from lucent.reference import guards
from lucent.reference.guards import safe_normalize


def test_guards_py_parses_the_values_in_guards_glsl():
    text = shader_path("guards.glsl").read_text()
    by_hand = {}
    for line in text.splitlines():
        tokens = line.split()
        if tokens[:1] == ["#define"] and tokens[1].startswith("LUCENT_"):
            by_hand[tokens[1]] = float(tokens[2].rstrip("fF"))
    assert set(by_hand) >= {"LUCENT_MIN_DIST_SQ", "LUCENT_MIN_LEN_SQ", "LUCENT_PI"}
    assert guards.DEFINES == by_hand
    assert guards.MIN_DIST_SQ == by_hand["LUCENT_MIN_DIST_SQ"]
    assert guards.MIN_LEN_SQ == by_hand["LUCENT_MIN_LEN_SQ"]
    assert guards.PI == pytest.approx(math.pi, abs=1e-15)
    # Editing the file changes what the twins use.
    edited = text.replace(
        f"LUCENT_MIN_DIST_SQ {text.split('LUCENT_MIN_DIST_SQ ')[1].split()[0]}",
        "LUCENT_MIN_DIST_SQ 2.5e-6",
    )
    assert guards.parse_defines(edited)["LUCENT_MIN_DIST_SQ"] == 2.5e-6


def test_parse_defines_on_synthetic_glsl():
    text = (
        "/* comment */\n"
        "#define LUCENT_A 1e-8\n"
        "  #  define LUCENT_B 2.5f // trailing\n"
        "#define LUCENT_C (3)  /* paren */\n"
        "#define LUCENT_D -.5E+2\n"
        "#define LUCENT_SQ(x) ((x) * (x))\n"  # function-like: not a constant
        "#define LUCENT_E LUCENT_A\n"  # not a number
        "#define OTHER_F 7\n"
        "float LUCENT_G = 1.0;\n"
    )
    parsed = guards.parse_defines(text)
    assert parsed == {"LUCENT_A": 1e-8, "LUCENT_B": 2.5, "LUCENT_C": 3, "LUCENT_D": -50.0}
    assert isinstance(parsed["LUCENT_C"], int)
    assert guards.parse_defines(text, prefix="OTHER_") == {"OTHER_F": 7}
    with pytest.raises(ValueError, match="twice"):
        guards.parse_defines("#define LUCENT_A 1\n#define LUCENT_A 2\n")


def test_every_guard_is_explained_where_defined():
    """Project rule: a numerical guard has a comment right above its #define (mathematical
    constants excepted)."""
    lines = shader_path("guards.glsl").read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("#define LUCENT_") and line.split()[1] not in {"LUCENT_PI"}:
            above = next(p.strip() for p in reversed(lines[:i]) if p.strip())
            assert above.endswith("*/") or above.startswith("//"), line


def test_safe_normalize_twin_closed_form():
    v = np.array([[3.0, 4.0, 0.0], [0.0, 0.0, -2e-9], [1e-11, 0.0, 0.0], [0.0, 0.0, 0.0]])
    out = safe_normalize(v)
    np.testing.assert_allclose(out[0], [0.6, 0.8, 0.0], rtol=1e-15)
    np.testing.assert_allclose(out[1], [0.0, 0.0, -1.0], rtol=1e-15)
    np.testing.assert_array_equal(out[2:], 0.0)  # |v|^2 = 1e-22 <= guard, and exactly 0
    # The result is v's direction wherever it is not zero.
    rng = np.random.default_rng(0)
    w = rng.normal(size=(1000, 3)) * 10.0 ** rng.uniform(-9, 9, (1000, 1))
    np.testing.assert_allclose(safe_normalize(w) * np.linalg.norm(w, axis=1)[:, None], w)
