"""The occlusion twin (lucent.reference.occlusion) against what it closes: GTAO's slice
formula is the integral of cos(theta - n) |sin theta| between the horizons, open slices weighed
by the projected normal's length average to exactly 1 over the half-turn of slices (so an
unoccluded surface keeps its world light), and the specular occlusion's limits. No bpy, no
GPU (blend_tests/render/test_twin_occlusion.py holds the GPU to the twin)."""

import numpy as np

from lucent.reference.occlusion import (
    gtao_slice_visibility,
    slice_visibility_integral,
    specular_occlusion,
)


def test_slice_formula_is_the_integral():
    rng = np.random.default_rng(1)
    n = rng.uniform(-1.4, 1.4, 200)
    h1 = n - rng.uniform(0.0, np.pi / 2, 200)
    h2 = n + rng.uniform(0.0, np.pi / 2, 200)
    h1, h2 = np.minimum(h1, 0.0), np.maximum(h2, 0.0)  # the horizons are either side of V
    np.testing.assert_allclose(
        gtao_slice_visibility(h1, h2, n), slice_visibility_integral(h1, h2, n), atol=1e-8
    )


def test_open_slices_average_to_one():
    """Every normal of the visible hemisphere: the mean over slice angles of |n_proj| times the
    open slice's visibility is 1 (the cosine-weighted hemisphere, GTAO's normalisation)."""
    rng = np.random.default_rng(2)
    V = np.array([0.0, 0.0, 1.0])
    phi = (np.arange(4000) + 0.5) / 4000 * np.pi
    side = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], -1)
    axis = np.cross(side, V)
    for _ in range(20):
        N = rng.normal(size=3)
        N[2] = abs(N[2])
        N /= np.linalg.norm(N)
        n_proj = N - axis * (axis @ N)[:, None]
        length = np.linalg.norm(n_proj, axis=1)
        n = np.arctan2(np.sum(n_proj * side, axis=1), n_proj @ V)
        open_slices = gtao_slice_visibility(n - np.pi / 2, n + np.pi / 2, n)
        assert abs(np.mean(length * open_slices) - 1.0) < 1e-6


def test_specular_occlusion_limits():
    NoV = np.linspace(0.0, 1.0, 11)
    for roughness in (0.0, 0.3, 1.0):
        np.testing.assert_array_equal(specular_occlusion(NoV, 1.0, roughness), 1.0)
        np.testing.assert_array_equal(specular_occlusion(NoV[:-1], 0.0, roughness), 0.0)
    ao = np.linspace(0.0, 1.0, 21)
    values = specular_occlusion(0.5, ao, 0.5)
    assert np.all(np.diff(values) >= 0.0) and np.all((values >= 0.0) & (values <= 1.0))


def test_sky_directions_cover_the_sphere_evenly():
    """The sky maps' Fibonacci directions: unit, no two alike, their mean ~0, and every
    hemisphere holds about half of them (cosine weights of an open sky sum to ~pi/4 each)."""
    from lucent.core.world.sky_plan import sky_directions

    d = sky_directions()
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0, rtol=1e-12)
    assert np.linalg.norm(d.mean(axis=0)) < 0.02
    gram = d @ d.T - 2.0 * np.eye(len(d))
    assert gram.max() < 0.97  # no two closer than ~14 degrees
    rng = np.random.default_rng(5)
    for n in rng.normal(size=(50, 3)):
        n /= np.linalg.norm(n)
        above = (d @ n > 0.0).mean()
        assert abs(above - 0.5) < 0.1


def test_sky_visibility_is_the_weighted_mean_of_lit_directions():
    from lucent.core.world.sky_plan import sky_directions
    from lucent.reference.occlusion import sky_visibility

    d = sky_directions()
    shares = np.full(len(d), 1.0 / len(d))
    N = np.array([[0.0, 0.0, 1.0]] * 3)
    lit = np.stack([np.ones(len(d)), np.zeros(len(d)), (d[:, 2] > 0.5).astype(float)])
    v = sky_visibility(N, d, shares, lit)
    w = np.maximum(d[:, 2], 0.0)
    np.testing.assert_allclose(v, [1.0, 0.0, (w * (d[:, 2] > 0.5)).sum() / w.sum()], rtol=1e-12)
    # Weighted by the light: a sky whose light is all in the lit directions is fully visible.
    bright = np.where(d[:, 2] > 0.5, 1.0, 0.0)
    np.testing.assert_allclose(sky_visibility(N[:1], d, bright, lit[2:]), [1.0], rtol=1e-12)
