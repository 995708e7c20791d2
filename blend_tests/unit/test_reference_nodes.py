"""The colour nodes' twin against Blender's definitions at their limits."""

import numpy as np

from lucent.core.material_ir import BLENDS
from lucent.reference.nodes import node_gamma, node_invert, node_mix_blend

A = np.array([[0.2, 0.5, 0.9]])
B = np.array([[0.6, 0.1, 0.4]])


def test_factor_zero_keeps_a_and_factor_one_is_the_blend():
    for blend in BLENDS:
        np.testing.assert_allclose(node_mix_blend(blend, [0.0], A, B), A)
    np.testing.assert_allclose(node_mix_blend("MULTIPLY", [1.0], A, B), A * B)
    np.testing.assert_allclose(node_mix_blend("SCREEN", [1.0], A, B), 1 - (1 - A) * (1 - B))
    np.testing.assert_allclose(node_mix_blend("MIX", [0.25], A, B), 0.75 * A + 0.25 * B)
    np.testing.assert_allclose(node_mix_blend("DIFFERENCE", [1.0], A, B), np.abs(A - B))


def test_invert_and_gamma():
    np.testing.assert_allclose(node_invert([1.0], A), 1 - A)
    np.testing.assert_allclose(node_gamma(A, [2.0]), A**2)
    assert node_gamma(np.array([[-0.5, 0.0, 0.5]]), [2.0])[0, 0] == -0.5  # as Cycles


def test_math_node_safe_division_and_power():
    from lucent.reference.nodes import node_math

    assert node_math("DIVIDE", [1.0], [0.0])[0] == 0.0
    assert node_math("POWER", [-2.0], [3.0])[0] == -8.0
    assert node_math("POWER", [-2.0], [0.5])[0] == 0.0
    assert node_math("MULTIPLY", [0.5], [0.8])[0] == 0.4
