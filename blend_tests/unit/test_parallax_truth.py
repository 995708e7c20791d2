"""Parallax occlusion mapping's real-time search (lucent.reference.parallax, the shader's twin)
against the ground truth (devkit/parallax_truth.py): the real-time
search (linear march by view angle, secant steps) within a quarter texel of the dense march
and bisection on the same bilinear height field up to 70 degrees from the normal; plain
parallax with offset limiting beside it; a zero scale is no mapping; grazing views stay
finite within the step bound. No bpy, no GPU (issue 10, point 4)."""

import numpy as np
import pytest

from devkit.parallax_truth import exact_hit, smooth_height
from lucent.reference.parallax import POM_MAX_STEPS, bilinear, pom_hit, pom_steps

SIZE_PX = 256
PLANE = 1.0  # world units the uv square spans
MIDLEVEL, SCALE = 0.5, 0.1  # relief on a 1 m plane, half above the mesh


def _height():
    return smooth_height(SIZE_PX)


def _views(angle_deg, count, rng):
    theta = np.radians(angle_deg)
    phi = rng.uniform(0, 2 * np.pi, count)
    return np.stack(
        [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.full(count, np.cos(theta))],
        axis=1,
    )


def _texel_error(a, b):
    d = (a - b + 0.5) % 1.0 - 0.5  # wrapped
    return np.linalg.norm(d, axis=1) * SIZE_PX


@pytest.mark.parametrize("angle", [0.0, 30.0, 50.0, 70.0])
def test_pom_is_within_a_quarter_texel_of_the_exact_hit(angle):
    rng = np.random.default_rng(int(angle) + 1)
    height = _height()
    uv0 = rng.uniform(0, 1, (400, 2))
    V = _views(angle, len(uv0), rng)
    exact = exact_hit(height, uv0, V, MIDLEVEL, SCALE, PLANE)
    got = pom_hit(height, uv0, V, MIDLEVEL, SCALE, PLANE)
    err = _texel_error(got, exact)
    # Plain parallax (offset limiting: the height at the base point along the view, not
    # divided by cos): the thesis's first step, reported beside it.
    h0 = (bilinear(height, uv0) - MIDLEVEL) * SCALE
    parallax = uv0 + h0[:, None] * V[:, :2] / PLANE
    print(
        f"{angle:.0f} deg: POM mean {err.mean():.4f} texel (p95 {np.percentile(err, 95):.3f}),"
        f" parallax {_texel_error(parallax, exact).mean():.2f} texel"
    )
    assert err.mean() <= 0.25
    # The exact hit lies on the displaced surface: its height is the ray's there.
    if angle > 0:  # uv = uv0 - t V.xy / size along the ray, whose height is -t V.z
        t = -np.sum((exact - uv0) * PLANE * V[:, :2], axis=1) / np.sum(V[:, :2] ** 2, axis=1)
        surface = (bilinear(height, exact) - MIDLEVEL) * SCALE
        np.testing.assert_allclose(-t * V[:, 2], surface, atol=1e-6)


def test_a_zero_scale_is_no_mapping():
    rng = np.random.default_rng(3)
    uv0 = rng.uniform(0, 1, (50, 2))
    got = pom_hit(_height(), uv0, _views(60.0, 50, rng), MIDLEVEL, 0.0, PLANE)
    np.testing.assert_array_equal(got, uv0)


def test_grazing_views_stay_finite_within_the_step_bound():
    rng = np.random.default_rng(4)
    V = _views(89.99, 30, rng)
    assert np.all(pom_steps(V[:, 2]) <= POM_MAX_STEPS)
    got = pom_hit(_height(), rng.uniform(0, 1, (30, 2)), V, MIDLEVEL, SCALE, PLANE)
    assert np.all(np.isfinite(got))


def test_a_lights_disc_over_the_horizon():
    """disc_fraction_above: all of the disc below its edge, half at its centre, none above,
    and a circular segment between (float64 against a 200 001-point sum)."""
    from lucent.reference.parallax import disc_fraction_above

    np.testing.assert_allclose(disc_fraction_above([-2.0, -1.0, 0.0, 1.0, 3.0]), [1, 1, 0.5, 0, 0])
    y = np.linspace(-1, 1, 200001)
    chord = 2 * np.sqrt(1 - y * y)
    for x in (-0.7, -0.2, 0.45):
        above = np.sum(np.where(y > x, chord, 0.0)) * (y[1] - y[0]) / np.pi
        assert abs(disc_fraction_above(x) - above) < 1e-5  # the sum: 2e-6


def test_soft_self_shadows_of_a_vanishing_light_are_the_hard_ones():
    """relief_shadow: a light narrower than MIN_SPREAD casts the hard shadow; a wide one
    lights part of the hard shadow and darkens part of the lit region (its penumbra)."""
    from lucent.reference.parallax import MIN_SPREAD, relief_shadow

    height = _height()
    rng = np.random.default_rng(3)
    uv = rng.random((2000, 2))
    hit_height = (bilinear(height, uv) - 0.5) * 0.1
    L = np.tile([0.0, np.cos(np.radians(15)), np.sin(np.radians(15))], (len(uv), 1))
    args = (height, uv, hit_height, L, 0.5, 0.1, 1.0)
    hard = relief_shadow(*args, soft=False)
    narrow = relief_shadow(*args, spread=0.5 * MIN_SPREAD, soft=True)
    wide = relief_shadow(*args, spread=np.tan(np.radians(8)), soft=True)
    np.testing.assert_array_equal(narrow, hard)
    assert 0.05 < np.mean(hard < 0.5) < 0.95
    assert np.any((hard < 0.01) & (wide > 0.05)) and np.any((hard > 0.99) & (wide < 0.95))
    assert np.all((wide >= 0.0) & (wide <= 1.0))
