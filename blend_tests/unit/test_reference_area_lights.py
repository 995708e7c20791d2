"""The area-light twin (lucent.reference.area_lights) against integrals it does not share code
with: a dense midpoint rule over the emitter (exact_irradiance), the closed form of a square
on its axis, and the far field (a Lambertian point of intensity L_e A). No bpy, no GPU
(blend_tests/render/test_twin_area_lights.py holds the GPU to the twin)."""

import math

import numpy as np
import pytest

from lucent.reference.area_lights import (
    ELLIPSE_EDGES,
    FAR_RATIO,
    exact_irradiance,
    light_area,
    vector_irradiance,
)

# A 1.5 x 1 m emitter 2 m up, shining down (its local x, y: the world's, so -z is down).
CENTER = np.array([0.0, 0.0, 2.0])
HALF_X = np.array([0.75, 0.0, 0.0])
HALF_Y = np.array([0.0, 0.5, 0.0])


def _receivers(rng, n, near=False):
    """Points under the light (some very near it, some past its edge so the horizon clips
    it) with random normals, keeping those the light reaches at all."""
    height = rng.uniform(1.85, 1.95, n) if near else rng.uniform(-1.0, 1.85, n)
    P = np.stack([rng.uniform(-2.5, 2.5, n), rng.uniform(-2.0, 2.0, n), height], -1)
    N = rng.normal(size=(n, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    return P, N


@pytest.mark.parametrize("ellipse", [False, True], ids=["rectangle", "ellipse"])
def test_edge_sum_is_the_emitters_integral(ellipse):
    """Lambert's edge sum with horizon clipping against the dense integral, relative to the
    irradiance a receiver facing the light gets at that point (so that a grazing or clipped
    receiver's small value is not divided by itself): the rectangle exact to the integral's
    own accuracy, the ellipse's polygon within what its edge count allows."""
    rng = np.random.default_rng(11)
    for near in (False, True):
        P, N = _receivers(rng, 40, near)
        edge = np.sum(vector_irradiance(P, N, CENTER, HALF_X, HALF_Y, ellipse) * N, -1)
        exact = exact_irradiance(P, N, CENTER, HALF_X, HALF_Y, ellipse, steps=700)
        # What a receiver there facing the light's centre gets (the twin's, as a scale only).
        facing = (CENTER - P) / np.linalg.norm(CENTER - P, axis=1, keepdims=True)
        scale = np.linalg.norm(
            vector_irradiance(P, facing, CENTER, HALF_X, HALF_Y, ellipse), axis=1
        )
        err = np.abs(edge - exact) / np.maximum(scale, 1e-12)
        clipped = (np.einsum("ij,ij->i", CENTER + HALF_X - P, N) < 0) | (
            np.einsum("ij,ij->i", CENTER - HALF_X - P, N) < 0
        )
        assert clipped.sum() > 5  # the horizon cuts the light for some of them
        bound = 5e-4 if ellipse else 5e-5
        if near and ellipse:
            bound = 1e-2  # a polygon's edge is felt this close to a disc's rim
        print(f"{'ellipse' if ellipse else 'rect'} near={near}: worst {err.max():.2e}")
        assert err.max() <= bound, (near, err.max())


def test_square_on_its_axis_is_the_closed_form():
    """A square of side a at height h, receiver on its axis facing it:
    E / L_e = 4 [x / sqrt(1 + x^2) atan(1 / sqrt(1 + x^2))], x = a / (2h) (the form factor of
    a parallel square, Howell's catalogue C-11, times pi)."""
    for ratio in (0.01, 0.1, 0.5, 1.0, 5.0, 50.0):
        h = 1.0
        half = 0.5 * ratio * h
        x = half / h
        closed = 4.0 * x / math.sqrt(1 + x * x) * math.atan(x / math.sqrt(1 + x * x))
        P, N = np.array([[0.0, 0.0, 2.0 - h]]), np.array([[0.0, 0.0, 1.0]])
        hx, hy = np.array([half, 0, 0]), np.array([0, half, 0])
        edge = float(np.sum(vector_irradiance(P, N, CENTER, hx, hy, False) * N))
        assert edge == pytest.approx(closed, rel=1e-12), ratio


def test_far_away_it_is_a_lambertian_point():
    """The edge sum tends to A cos(theta_l) cos(theta_r) / d^2 as (diagonal / d)^2; beyond
    FAR_RATIO diagonals the twin (and the shader) switch to that form, so across the switch
    the two agree to the bound LUCENT_AREA_FAR_RATIO's comment gives (5e-5)."""
    rng = np.random.default_rng(3)
    diagonal = 2.0 * np.hypot(np.linalg.norm(HALF_X), np.linalg.norm(HALF_Y))
    for ellipse in (False, True):
        direction = rng.normal(size=(50, 3))
        direction[:, 2] = -np.abs(direction[:, 2]) - 0.3
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        for ratio in (10.0, 30.0, 0.999 * FAR_RATIO):
            d = ratio * diagonal
            P, N = CENTER + d * direction, -direction
            edge = np.sum(vector_irradiance(P, N, CENTER, HALF_X, HALF_Y, ellipse) * N, -1)
            point = light_area(HALF_X, HALF_Y, ellipse) * -direction[:, 2] / d**2
            worst = np.abs(edge / point - 1.0).max()
            assert worst <= 0.5 / ratio**2, (ellipse, ratio, worst)
        assert 0.5 / FAR_RATIO**2 <= 5e-5


def test_nothing_behind_or_below_the_horizon():
    P = np.array([[0.0, 0.0, 2.5], [0.0, 0.0, 2.0], [0.0, 0.0, 0.0], [5.0, 0.0, 1.99]])
    N = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]])
    for ellipse in (False, True):
        phi = vector_irradiance(P, N, CENTER, HALF_X, HALF_Y, ellipse)
        np.testing.assert_array_equal(phi[:3], 0.0)  # behind, in its plane, facing away
        assert np.sum(phi[3] * N[3]) == 0.0  # wholly below the horizon


def test_ellipse_polygon_matches_the_area():
    """The polygon's radius is scaled so its area is the ellipse's (the far field exact)."""
    from lucent.reference.area_lights import polygon_offsets

    o = polygon_offsets(True)
    shoelace = 0.5 * np.sum(o[:, 0] * np.roll(o[:, 1], -1) - np.roll(o[:, 0], -1) * o[:, 1])
    assert len(o) == ELLIPSE_EDGES
    assert shoelace == pytest.approx(math.pi, rel=1e-12)
