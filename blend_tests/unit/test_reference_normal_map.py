"""The Normal Map twin's own maths: a flat colour keeps N, strength 0 gives the shading normal,
a mirrored UV (bitangent sign -1) mirrors the tilt along B only."""

import numpy as np

from lucent.reference.normal_map import normal_map_tangent

N, T = np.array([[0.0, 0.0, 1.0]]), np.array([[1.0, 0.0, 0.0]])


def test_flat_colour_and_strength_limits():
    flat = normal_map_tangent(N, T, [1.0], [[0.5, 0.5, 1.0]], [1.0])
    np.testing.assert_allclose(flat, N)
    tilted = [[0.8, 0.5, 0.9]]
    assert abs(normal_map_tangent(N, T, [1.0], tilted, [1.0])[0, 0]) > 0.3
    np.testing.assert_allclose(normal_map_tangent(N, T, [1.0], tilted, [0.0]), N)
    half = normal_map_tangent(N, T, [1.0], tilted, [0.5])[0]
    full = normal_map_tangent(N, T, [1.0], tilted, [1.0])[0]
    assert 0.0 < half[0] < full[0]  # Strength scales the tilt in tangent space


def test_bitangent_sign_mirrors_only_b():
    colour = [[0.7, 0.8, 0.9]]
    plus = normal_map_tangent(N, T, [1.0], colour, [1.0])[0]
    minus = normal_map_tangent(N, T, [-1.0], colour, [1.0])[0]
    np.testing.assert_allclose(plus[[0, 2]], minus[[0, 2]])
    assert plus[1] > 0.0 and minus[1] == -plus[1]


def test_bump_shadowing_term():
    from lucent.reference.normal_map import bump_shadowing_term

    Ns = np.array([[0.0, 0.0, 1.0]])
    tilted = np.array([[np.sin(0.4), 0.0, np.cos(0.4)]])
    assert bump_shadowing_term(Ns, Ns, [[0.3, 0.0, 0.95]], True)[0] == 1.0  # no map: 1
    behind = [[0.99, 0.0, -0.05]]  # below the smooth surface, above the mapped one
    assert bump_shadowing_term(Ns, tilted, behind, False)[0] == 0.0
    grazing, steep = ([[np.sin(a), 0.0, np.cos(a)]] for a in (1.4, 0.2))
    g_grazing = bump_shadowing_term(Ns, tilted, grazing, True)[0]
    g_steep = bump_shadowing_term(Ns, tilted, steep, True)[0]
    assert 0.0 < g_grazing < g_steep < 1.0  # diffuse fades towards the terminator
    assert bump_shadowing_term(Ns, tilted, grazing, False)[0] == 1.0  # not for glossy
