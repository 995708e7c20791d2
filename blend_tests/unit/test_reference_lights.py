"""The lights twin (lucent.reference.lights) against closed forms: spot_attenuation is Cycles'
smoothstep, a point light is inverse square, a sun is constant, an area light is a Lambertian
point, a spot is a masked point light (elliptic under non-uniform scale); and its kind codes
are the renderer's. No bpy, no GPU (blend_tests/render/test_twin_lights.py compares it with
the GPU)."""

import math

import numpy as np
import pytest

from devkit.twin_checks import (
    SPOT_BLENDS,
    SPOT_SIZES_DEG,
    cone_direction,
    rotations,
    smoothstep01,
    unit,
)
from lucent.core.blocks import KIND_CODES
from lucent.core.light_units import radiometric_intensity, spot_cone
from lucent.reference import guards
from lucent.reference.lights import light_sample, spot_attenuation


def test_kind_codes_are_the_glsl_ones():
    from lucent.reference.lights import KINDS

    assert KINDS == {f"LIGHT_{kind}": code for kind, code in KIND_CODES.items()}


# -- spot_attenuation -----------------------------------------------------------------------


def test_spot_attenuation_twin_is_cycles_smoothstep():
    """Cycles: smoothstep(0, 1, (cos(angle) - cos(size/2)) / ((1 - cos(size/2)) * blend)),
    zero outside the cone, no cos(angle) factor; the angle built here by trigonometry."""
    rng = np.random.default_rng(4)
    for size in SPOT_SIZES_DEG:
        for blend in SPOT_BLENDS:
            cos_half, smooth = spot_cone(math.radians(size), blend)
            theta = rng.uniform(0.0, math.pi, 2000)
            local = cone_direction(theta, rng.uniform(0, 2 * math.pi, 2000)) * 3.7
            got = spot_attenuation(local, cos_half, smooth)
            half = 0.5 * math.radians(size)
            if blend == 0.0:
                expected = (theta < half).astype(float)
            else:
                x = (np.cos(theta) - math.cos(half)) / ((1.0 - math.cos(half)) * blend)
                expected = np.where(theta < half, smoothstep01(x), 0.0)
            np.testing.assert_allclose(got, expected, atol=1e-12, err_msg=f"{size} {blend}")
    # On the axis the spot is full, at the light (zero vector) it is off, not NaN.
    assert spot_attenuation([0.0, 0.0, -1.0], *spot_cone(math.radians(45), 1.0)) == 1.0
    assert spot_attenuation([0.0, 0.0, 0.0], *spot_cone(math.radians(180), 1.0)) == 0.0


# -- light_sample ---------------------------------------------------------------------------


def _point_light_case(rng, n, power):
    light = rng.uniform(-2, 2, (n, 3))
    d = 10.0 ** rng.uniform(-3, 3, n)
    direction = unit(rng.normal(size=(n, 3)))
    P = light + direction * d[:, None]
    intensity = radiometric_intensity("POINT", (1.0, 0.5, 2.0), power)
    return light, d, direction, P, intensity


def _sample(kind, light, P, intensity, axis=(0, 0, -1), soft=0.0, shape=(-1, 0), frame=None):
    frame = np.eye(3) if frame is None else frame
    return light_sample(kind, light, axis, soft, intensity, shape, frame, P)


def test_point_light_twin_is_inverse_square():
    """E = P / (4 pi d^2) at normal incidence; with a soft radius, P / (4 pi (d^2 + r^2))."""
    rng = np.random.default_rng(6)
    power, color = 250.0, np.array([1.0, 0.5, 2.0])
    light, d, direction, P, intensity = _point_light_case(rng, 1000, power)
    for r in (0.0, 0.1, 1.0):
        s = _sample(KIND_CODES["POINT"], light, P, intensity, soft=r * r)
        expected = power * color / (4 * math.pi * (d * d + r * r))[:, None]
        np.testing.assert_allclose(s.irradiance, expected, rtol=1e-12)
        np.testing.assert_allclose(s.L, -direction, atol=1e-12)
    # Inside the guard: finite, the clamped value, and no direction.
    s = _sample(KIND_CODES["POINT"], light[:1], light[:1], intensity)
    np.testing.assert_allclose(s.irradiance, intensity[None] / guards.MIN_DIST_SQ, rtol=1e-15)
    np.testing.assert_array_equal(s.L, 0.0)


def test_sun_twin_is_constant_irradiance():
    axis = unit(np.array([[0.3, -0.2, -1.0]]))
    s = _sample(
        KIND_CODES["SUN"], np.zeros(3), np.array([[5.0, 1.0, -2.0]]), [3.0, 3.0, 3.0], axis=axis
    )
    np.testing.assert_allclose(s.irradiance, [[3.0, 3.0, 3.0]])
    np.testing.assert_allclose(s.L, -axis)


def test_area_light_twin_is_a_lambertian_point():
    """E = (P / pi) cos(theta) / d^2 in front of the emitter, 0 behind it."""
    rng = np.random.default_rng(7)
    power, n = 80.0, 2000
    rot = rotations(rng, n)
    axis = -rot[:, :, 2]
    theta = rng.uniform(0.0, math.pi, n)
    d = 10.0 ** rng.uniform(-2, 2, n)
    offset = np.einsum("nij,nj->ni", rot, cone_direction(theta, rng.uniform(0, 6.3, n)))
    P = offset * d[:, None]
    intensity = radiometric_intensity("AREA", (1.0, 1.0, 1.0), power)
    s = _sample(KIND_CODES["AREA"], np.zeros(3), P, intensity, axis=axis)
    expected = power / math.pi * np.maximum(np.cos(theta), 0.0) / d**2
    np.testing.assert_allclose(s.irradiance[:, 0], expected, rtol=1e-10, atol=1e-12)


def test_spot_light_twin_is_masked_point_light():
    """E = P / (4 pi d^2) * Cycles' smoothstep of the angle to the axis (uniform scale)."""
    rng = np.random.default_rng(8)
    power, n = 120.0, 3000
    intensity = radiometric_intensity("SPOT", (1.0, 1.0, 1.0), power)
    rot = rotations(rng, n)
    for size in (30.0, 90.0, 180.0):
        for blend in (0.0, 0.3, 1.0):
            cos_half, smooth = spot_cone(math.radians(size), blend)
            theta = rng.uniform(0.0, math.pi, n)
            d = 10.0 ** rng.uniform(-1, 1, n)
            local = cone_direction(theta, rng.uniform(0, 6.3, n))
            P = np.einsum("nij,nj->ni", rot, local) * d[:, None]
            s = _sample(
                KIND_CODES["SPOT"],
                np.zeros(3),
                P,
                intensity,
                axis=-rot[:, :, 2],
                shape=(cos_half, smooth),
                frame=np.swapaxes(rot, 1, 2),
            )
            half = math.radians(size) / 2
            if blend == 0.0:
                mask = (theta < half).astype(float)
            else:
                mask = np.where(
                    theta < half,
                    smoothstep01((np.cos(theta) - math.cos(half)) / ((1 - math.cos(half)) * blend)),
                    0.0,
                )
            expected = power / (4 * math.pi * d**2) * mask
            np.testing.assert_allclose(s.irradiance[:, 0], expected, rtol=1e-10, atol=1e-14)


def test_spot_light_twin_non_uniform_scale_is_an_elliptic_cone():
    """A spot scaled (sx, sy, sz) has its edge where tan(angle) = tan(size/2) * sx / sz along
    local x (sy along y), as in Cycles; the falloff still uses the world distance."""
    sx, sy, sz = 2.0, 0.5, 1.5
    size = math.radians(40.0)
    cos_half, smooth = spot_cone(size, 0.0)
    rot = rotations(np.random.default_rng(9), 1)[0]
    frame = rot.T / np.array([sx, sy, sz])[:, None]
    intensity = np.ones(3)
    for along, s_axis in ((0, sx), (1, sy)):
        edge = math.atan(math.tan(size / 2) * s_axis / sz)
        for factor, inside in ((0.999, 1.0), (1.001, 0.0)):
            a = edge * factor
            local = np.zeros(3)
            local[along], local[2] = math.sin(a), -math.cos(a)
            d = 2.5
            P = rot @ local * d
            s = _sample(
                KIND_CODES["SPOT"],
                np.zeros(3),
                P[None],
                intensity,
                shape=(cos_half, smooth),
                frame=frame,
            )
            np.testing.assert_allclose(s.irradiance[0], inside / d**2, rtol=1e-12)


def test_light_disc_quadrature_integrates_the_disc():
    """The soft disc's weights integrate its radiance: for a constant lobe their sum tends to
    (d^2 + r^2) (2 / r^2) (1 - d / sqrt(d^2 + r^2)), the disc's solid-angle integral of
    d / dist^3 per unit irradiance; a hard light's and a sun's weights sum to 1; mirrored
    pairs average to the centre's direction."""
    from lucent.reference.lights import LIGHT_POINT, LIGHT_SUN, light_disc_direction

    centre, P, axis = np.array([0.0, 0.0, 5.0]), np.zeros(3), np.array([0.0, 0.0, -1.0])
    d, r = 5.0, 1.5
    count = 2000
    total = sum(
        light_disc_direction(LIGHT_POINT, centre, axis, r, True, P, k, count, 0.5)[1]
        for k in range(count)
    )
    exact = (d * d + r * r) * (2.0 / (r * r)) * (1.0 - d / np.sqrt(d * d + r * r))
    assert total == pytest.approx(exact, rel=1e-4)
    for kind, soft in ((LIGHT_POINT, False), (LIGHT_SUN, True)):
        weights = [
            light_disc_direction(kind, centre, axis, 0.3, soft, P, k, 7, 0.3)[1] for k in range(7)
        ]
        assert sum(weights) == pytest.approx(1.0)
    a = light_disc_direction(LIGHT_POINT, centre, axis, r, True, P, 0, 2, 0.7)[0]
    b = light_disc_direction(LIGHT_POINT, centre, axis, r, True, P, 1, 2, 0.7)[0]
    mean = (a + b) / 2
    np.testing.assert_allclose(mean / np.linalg.norm(mean), [0.0, 0.0, 1.0], atol=1e-12)
