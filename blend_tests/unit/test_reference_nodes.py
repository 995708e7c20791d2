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


def test_ramp_lookup_is_cycles_table_read():
    from lucent.reference.nodes import ramp_lookup

    table = np.stack([np.linspace(0, 1, 256)] * 4, axis=1)
    np.testing.assert_allclose(ramp_lookup(table, [0.5]), [[0.5] * 4])
    np.testing.assert_allclose(ramp_lookup(table, [2.0]), [[1.0] * 4])  # no extrapolation
    step = ramp_lookup(table, [0.5], constant=True)[0, 0]
    assert step == table[127, 0]  # Constant: the entry below, as rgb_ramp_lookup


def test_map_range_and_clamp():
    from lucent.reference.nodes import node_clamp, node_map_range

    assert node_map_range([0.5], [0.0], [1.0], [10.0], [20.0])[0] == 15.0
    assert node_map_range([2.0], [0.0], [1.0], [10.0], [20.0])[0] == 20.0
    assert node_map_range([2.0], [0.0], [1.0], [10.0], [20.0], False)[0] == 30.0
    assert node_map_range([0.5], [1.0], [1.0], [10.0], [20.0])[0] == 10.0
    assert node_clamp([0.5], [1.0], [0.0], True)[0] == 0.5
    assert node_clamp([0.5], [1.0], [0.0], False)[0] == 0.0


def test_hue_saturation_value_against_colorsys():
    import colorsys

    from lucent.reference.nodes import node_hsv_to_rgb, node_hue_sat_val, node_rgb_to_hsv

    rgb = np.random.default_rng(5).random((200, 3))
    rgb[:5] = [[0.3, 0.3, 0.3], [0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]  # grey, pure hues
    expected = np.array([colorsys.rgb_to_hsv(*c) for c in rgb])
    np.testing.assert_allclose(node_rgb_to_hsv(rgb), expected, atol=1e-12)
    np.testing.assert_allclose(node_hsv_to_rgb(expected), rgb, atol=1e-12)
    ones = np.ones(len(rgb))
    # Blender's defaults (Hue 0.5, Saturation 1, Value 1) leave a colour as it is.
    np.testing.assert_allclose(node_hue_sat_val(rgb, 0.5, 1.0, 1.0, ones), rgb, atol=1e-12)
    # Hue 0.5 + 1/3 turns red into green; Saturation 0 gives the grey of the maximum.
    red = np.array([[0.8, 0.0, 0.0]])
    np.testing.assert_allclose(
        node_hue_sat_val(red, 0.5 + 1 / 3, 1, 1, [1.0]), [[0, 0.8, 0]], atol=1e-9
    )
    np.testing.assert_allclose(node_hue_sat_val(red, 0.5, 0.0, 2.0, [1.0]), [[1.6, 1.6, 1.6]])
    # Factor 0 keeps the input.
    np.testing.assert_allclose(node_hue_sat_val(rgb, 0.1, 3.0, 0.2, 0 * ones), rgb)


def test_rgb_curves_table_read_and_extrapolation():
    from lucent.reference.nodes import node_rgb_curves

    x = np.linspace(0.0, 1.0, 256)
    table = np.stack([x, x**2, 1.0 - x], axis=1)  # identity, square, inverse
    color = np.array([[0.5, 0.5, 0.25], [1.5, -0.5, 2.0]])
    out = node_rgb_curves(table, 0.0, 1.0, False, color, [1.0, 1.0])
    np.testing.assert_allclose(out[0], [0.5, 0.25, 0.75], atol=1e-5)
    np.testing.assert_allclose(out[1], [1.0, 0.0, 0.0])  # held at the ends
    out = node_rgb_curves(table, 0.0, 1.0, True, color, [1.0, 1.0])
    np.testing.assert_allclose(out[1, [0, 2]], [1.5, -1.0])  # the end slopes carry on
    # The range of the curves places the colour: x in [0, 2] halves the colour first.
    np.testing.assert_allclose(
        node_rgb_curves(table, 0.0, 2.0, False, color, [1.0, 1.0])[0, 0], 0.25
    )
    np.testing.assert_allclose(node_rgb_curves(table, 0.0, 1.0, True, color, [0.0, 0.0]), color)


def test_float_curve_is_one_channel_of_the_rgb_rule():
    from lucent.reference.nodes import node_float_curve, node_rgb_curves

    x = np.linspace(0.0, 1.0, 256)
    table = np.sqrt(x)
    values = np.array([-0.3, 0.0, 0.09, 0.5, 1.0, 1.7])
    for extrapolate in (False, True):
        rgb = node_rgb_curves(
            np.stack([table] * 3, 1),
            -0.2,
            1.2,
            extrapolate,
            np.stack([values] * 3, 1),
            np.full(6, 0.7),
        )
        single = node_float_curve(table, -0.2, 1.2, extrapolate, values, np.full(6, 0.7))
        np.testing.assert_allclose(single, rgb[:, 0])
    np.testing.assert_allclose(
        node_float_curve(table, 0.0, 1.0, False, [0.25], [1.0]), [0.5], atol=2e-3
    )


def test_math_node_unary_and_modulo_as_cycles():
    from lucent.reference.nodes import node_math

    assert node_math("SQRT", [-4.0], [0.0])[0] == 0.0  # safe_sqrtf
    assert node_math("MODULO", [-5.0], [3.0])[0] == -2.0  # fmodf: the sign of a
    assert node_math("FLOORED_MODULO", [-5.0], [3.0])[0] == 1.0
    assert (
        node_math("MODULO", [5.0], [0.0])[0] == 0.0 == node_math("FLOORED_MODULO", [5.0], [0.0])[0]
    )
    assert node_math("SIGN", [0.0], [0.0])[0] == 0.0 and node_math("SIGN", [-3.0], [0.0])[0] == -1.0
    assert node_math("ROUND", [-2.5], [0.0])[0] == -2.0  # floorf(a + 0.5)
    assert node_math("FRACT", [-0.25], [0.0])[0] == 0.75
    assert (
        node_math("LESS_THAN", [1.0], [2.0])[0] == 1.0
        and node_math("GREATER_THAN", [1.0], [2.0])[0] == 0.0
    )
