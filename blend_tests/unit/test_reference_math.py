"""Fast NumPy-only checks of the renderer core's math: light units, AA offsets, culling and
the light block layout. No render, no GPU context."""

import math

import numpy as np
import pytest

from devkit.std140 import std140_layout
from lucent.core import aa_pattern, blocks, culling
from lucent.core.blocks import KIND_CODES, pack_lights
from lucent.core.light_units import radiometric_intensity, spot_cone
from lucent.core.limits import UNIFORM_LIGHTS_MAX
from lucent.core.scene_data import LightData

# -- light units ----------------------------------------------------------------------------

COLOR = (1.0, 0.5, 0.25, 1.0)  # RGBA as Blender stores a light colour: alpha is ignored


@pytest.mark.parametrize("kind", ["POINT", "SPOT"])
def test_point_and_spot_intensity_is_power_over_the_sphere(kind):
    intensity = radiometric_intensity(kind, COLOR, 100.0)
    np.testing.assert_allclose(intensity, np.array(COLOR[:3]) * 100.0 / (4.0 * math.pi))
    # An isotropic emitter of intensity I radiates 4 pi I: the power back.
    np.testing.assert_allclose(4.0 * math.pi * intensity, np.array(COLOR[:3]) * 100.0)


def test_sun_strength_is_irradiance():
    np.testing.assert_allclose(radiometric_intensity("SUN", COLOR, 3.0), np.array(COLOR[:3]) * 3)


def test_area_intensity_is_lambertian_on_axis():
    intensity = radiometric_intensity("AREA", COLOR, 50.0)
    np.testing.assert_allclose(intensity, np.array(COLOR[:3]) * 50.0 / math.pi)
    # I(theta) = I_axis cos(theta) over the front hemisphere radiates pi I_axis = P.
    theta = (np.arange(20000) + 0.5) * (0.5 * math.pi / 20000)
    flux = 2 * math.pi * np.sum(np.cos(theta) * np.sin(theta)) * (0.5 * math.pi / 20000)
    np.testing.assert_allclose(flux * intensity, np.array(COLOR[:3]) * 50.0, rtol=1e-8)
    # normalize off: P / pi per m^2, so the intensity scales with the area.
    np.testing.assert_allclose(
        radiometric_intensity("AREA", COLOR, 50.0, unnormalized_area=2.5), intensity * 2.5
    )


@pytest.mark.parametrize("exposure", [-2.0, 0.0, 1.5])
def test_exposure_scales_by_powers_of_two(exposure):
    for kind in KIND_CODES:
        np.testing.assert_allclose(
            radiometric_intensity(kind, COLOR, 10.0, exposure),
            radiometric_intensity(kind, COLOR, 10.0) * 2.0**exposure,
        )


def test_unknown_light_kind_is_an_error():
    with pytest.raises(ValueError, match="MESH"):
        radiometric_intensity("MESH", COLOR, 1.0)


@pytest.mark.parametrize("size_deg", [1.0, 45.0, 90.0, 180.0])
@pytest.mark.parametrize("blend", [0.0, 0.15, 1.0])
def test_spot_cone_as_cycles_derives_it(size_deg, blend):
    cos_half, smooth = spot_cone(math.radians(size_deg), blend)
    assert cos_half == pytest.approx(math.cos(math.radians(size_deg) / 2), abs=1e-15)
    assert smooth == pytest.approx((1.0 - cos_half) * blend, abs=1e-15)
    assert 0.0 <= smooth <= 1.0 - cos_half + 1e-15  # the blend never reaches past the axis


# -- AA sample offsets ----------------------------------------------------------------------


def _blackman_harris(x, radius):
    """Cycles' film filter (util/math: filter_func_blackman_harris), written independently;
    Cycles passes it twice the filter width, so the window spans [-radius, radius]."""
    t = 2.0 * math.pi * (x / (2.0 * radius) + 0.5)
    return 0.35875 - 0.48829 * np.cos(t) + 0.14128 * np.cos(2 * t) - 0.01168 * np.cos(3 * t)


@pytest.mark.parametrize("count", [2, 7, 8, 16, 33])
def test_pattern_is_antithetic_so_the_image_is_not_shifted(count):
    """Every offset has its mirror: the mean is zero to rounding, so no sub-pixel shift."""
    offsets = aa_pattern.sample_offsets(count, 1.5)
    np.testing.assert_allclose(offsets.mean(axis=0), 0.0, atol=1e-12)
    rest = offsets[count % 2 :]
    np.testing.assert_allclose(rest[0::2], -rest[1::2], atol=1e-12)
    if count % 2:
        np.testing.assert_array_equal(offsets[0], 0.0)  # odd counts include the centre


def test_one_sample_is_exactly_the_pixel_centre():
    for width in (0.5, 1.5, 3.0):
        np.testing.assert_array_equal(aa_pattern.sample_offsets(1, width)[0], 0.0)


@pytest.mark.parametrize("width", [0.5, 1.5, 3.0])
def test_offsets_stay_inside_the_filter(width):
    offsets = aa_pattern.sample_offsets(4096, width)
    assert offsets.shape == (4096, 2)
    assert np.all(np.abs(offsets) <= width)


@pytest.mark.parametrize("width", [1.0, 1.5, 2.5])
def test_offsets_are_distributed_like_blackman_harris(width):
    """Per axis, the fraction of offsets in each bin equals the normalised filter's mass there.

    R2 is low-discrepancy, so 2^15 samples match far better than Monte Carlo's 1/sqrt(n):
    measured 1.1e-4 per bin (bins hold ~1/32), allowed 5e-4; a Gaussian of the same variance
    is off by 4e-3 and a tent of the same width by 2.7e-2.
    """
    count, bins = 1 << 15, 32
    offsets = aa_pattern.sample_offsets(count, width)
    edges = np.linspace(-width, width, bins + 1)
    x = np.linspace(-width, width, 320001)
    density = _blackman_harris(x, width)
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(x))])
    expected = np.diff(np.interp(edges, x, cdf / cdf[-1]))
    for axis in range(2):
        observed = np.histogram(offsets[:, axis], bins=edges)[0] / count
        np.testing.assert_allclose(observed, expected, atol=5e-4)
    # Moments of the filter: mean 0, variance of the normalised window.
    variance = np.sum(density * x * x) / np.sum(density)  # uniform grid: the step cancels
    np.testing.assert_allclose(offsets.mean(axis=0), 0.0, atol=1e-3 * width)
    np.testing.assert_allclose(offsets.var(axis=0), variance, rtol=1e-3)


@pytest.mark.parametrize("width", [0.0, -1.0])
def test_zero_filter_size_samples_the_centre(width):
    offsets = aa_pattern.sample_offsets(8, width)
    assert offsets.shape == (8, 2)
    np.testing.assert_array_equal(offsets, 0.0)


def test_at_least_one_sample():
    with pytest.raises(ValueError):
        aa_pattern.sample_offsets(0, 1.5)


# -- frustum culling ------------------------------------------------------------------------


def _perspective(fov_y, aspect, near, far):
    f = 1.0 / math.tan(0.5 * fov_y)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def _look_at(eye, target, up=(0.0, 0.0, 1.0)):
    eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    back = eye - target
    back /= np.linalg.norm(back)
    right = np.cross(up, back)
    right /= np.linalg.norm(right)
    m = np.eye(4)
    m[:3, :3] = np.stack([right, np.cross(back, right), back])
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def _random_boxes(rng, n):
    lo = rng.uniform(-3.0, 3.0, (n, 3))
    hi = lo + rng.uniform(0.01, 4.0, (n, 3))
    q, r = np.linalg.qr(rng.normal(size=(n, 3, 3)))
    matrices = np.tile(np.eye(4), (n, 1, 1))
    matrices[:, :3, :3] = q * np.sign(np.diagonal(r, axis1=1, axis2=2))[:, None, :]
    matrices[:, :3, :3] *= rng.uniform(0.2, 3.0, (n, 1, 3))  # non-uniform scale
    matrices[:, :3, 3] = rng.uniform(-40.0, 40.0, (n, 3))
    return lo, hi, matrices


def _inside_frustum(points_world, view_projection):
    """(..., 3) world points -> True where inside the clip volume |x|, |y|, |z| <= w."""
    h = np.concatenate([points_world, np.ones(points_world.shape[:-1] + (1,))], axis=-1)
    clip = h @ view_projection.T
    w = clip[..., 3:4]
    return np.all(np.abs(clip[..., :3]) <= w, axis=-1)


def _to_world(matrices, points):
    return np.einsum("nij,nkj->nki", matrices[:, :3, :3], points) + matrices[:, None, :3, 3]


@pytest.fixture(scope="module")
def culling_case():
    rng = np.random.default_rng(7)
    lo, hi, matrices = _random_boxes(rng, 3000)
    view_projection = _perspective(math.radians(50), 1.5, 0.1, 60.0) @ _look_at(
        (12.0, -15.0, 6.0), (0.0, 0.0, 0.0)
    )
    mask = culling.visible_mask(lo, hi, matrices, view_projection)
    return rng, lo, hi, matrices, view_projection, mask


def test_culling_keeps_every_box_with_a_corner_in_view(culling_case):
    _rng, lo, hi, matrices, view_projection, mask = culling_case
    corners = lo[:, None, :] + (hi - lo)[:, None, :] * culling._CORNER_BITS[None]
    corner_in_view = _inside_frustum(_to_world(matrices, corners), view_projection).any(axis=1)
    assert corner_in_view.sum() > 100 and (~mask).sum() > 100  # both cases occur
    assert np.all(mask[corner_in_view])


def test_culled_boxes_have_no_point_in_view(culling_case):
    """Conservative: a culled box lies wholly outside (no sampled interior point in view)."""
    rng, lo, hi, matrices, view_projection, mask = culling_case
    culled = np.flatnonzero(~mask)
    u = rng.uniform(size=(len(culled), 256, 3))
    points = lo[culled, None, :] + (hi - lo)[culled, None, :] * u
    assert not _inside_frustum(_to_world(matrices[culled], points), view_projection).any()


def test_culling_is_the_all_corners_behind_one_plane_rule(culling_case):
    _rng, lo, hi, matrices, view_projection, mask = culling_case
    for i in range(0, len(mask), 7):
        corners = [
            lo[i] + (hi[i] - lo[i]) * np.array([(c >> k) & 1 for k in range(3)]) for c in range(8)
        ]
        clip = [view_projection @ matrices[i] @ np.append(c, 1.0) for c in corners]
        culled = any(
            all(sign * c[axis] > c[3] for c in clip) for axis in range(3) for sign in (-1, 1)
        )
        assert mask[i] == (not culled), i


def test_box_around_the_camera_is_visible():
    view_projection = _perspective(math.radians(50), 1.0, 0.1, 60.0)
    mask = culling.visible_mask(
        np.array([[-100.0, -100.0, -100.0], [-1.0, -1.0, 5.0]]),
        np.array([[100.0, 100.0, 100.0], [1.0, 1.0, 6.0]]),  # the second is behind the camera
        np.tile(np.eye(4), (2, 1, 1)),
        view_projection,
    )
    np.testing.assert_array_equal(mask, [True, False])
    assert culling.visible_mask(np.zeros((0, 3)), np.zeros((0, 3)), [], view_projection).shape == (
        0,
    )


# -- light block ----------------------------------------------------------------------------


def _light(kind, i):
    rotation = np.linalg.qr(np.random.default_rng(i).normal(size=(3, 3)))[0]
    return LightData(
        kind=kind,
        position=np.array([i + 0.25, -i - 0.5, 2.0 * i]),
        axis=-rotation[:, 2],
        intensity=np.array([0.1 * i, 0.2 * i, 0.3 * i]),
        spot_cos_half=math.cos(0.1 * i),
        spot_smooth=0.01 * i,
        spot_frame=rotation.T / np.array([1.0, 2.0, 0.5])[:, None],
        soft_radius_sq=0.04 * i,
        half_x=rotation[:, 0] * 0.5 * (i + 1),
        half_y=rotation[:, 1] * 0.25,
        ellipse=i % 2 == 1,
    )


def test_pack_lights_matches_the_std140_typedef():
    lights = [_light(kind, i) for i, kind in enumerate(["POINT", "SUN", "SPOT", "AREA", "SPOT"])]
    ambient = (0.05, 0.1, 0.2)
    block = pack_lights(lights, ambient)
    layout, size = std140_layout(blocks.LIGHTS.typedef())
    assert block.dtype == np.float32 and block.nbytes == size
    assert list(layout) == [m.name for m in blocks.LIGHTS.members]
    vec4 = block.reshape(-1, 4)

    def member(name, i=0):
        offset, count = layout[name]
        assert i < count
        return vec4[offset // 16 + i]

    f32 = np.float32
    for i, light in enumerate(lights):
        np.testing.assert_array_equal(member("position_kind", i)[:3], light.position.astype(f32))
        assert member("position_kind", i)[3] == KIND_CODES[light.kind]
        np.testing.assert_array_equal(member("axis", i)[:3], light.axis.astype(f32))
        assert member("axis", i)[3] == f32(light.soft_radius_sq)
        np.testing.assert_array_equal(member("intensity", i)[:3], light.intensity.astype(f32))
        np.testing.assert_array_equal(
            member("shape", i)[:2], np.array([light.spot_cos_half, light.spot_smooth], f32)
        )
        rows = light.spot_frame
        if light.kind == "AREA":  # its emitter instead (area_light_sample.glsl)
            rows = [light.half_x, light.half_y, (float(light.ellipse), light.area, 0.0)]
            assert light.area == pytest.approx(
                (np.pi if light.ellipse else 4.0)
                * np.linalg.norm(light.half_x)
                * np.linalg.norm(light.half_y)
            )
        for row, name in enumerate(("spot_x", "spot_y", "spot_z")):
            np.testing.assert_array_equal(member(name, i)[:3], np.asarray(rows[row], f32))
    # Unused slots are zero, so a stale light can never be read.
    for name in [m.name for m in blocks.LIGHTS.members if m.count]:
        for i in range(len(lights), UNIFORM_LIGHTS_MAX):
            np.testing.assert_array_equal(member(name, i), 0.0)
    np.testing.assert_array_equal(member("ambient_count"), np.array([*ambient, len(lights)], f32))


def test_kind_codes_match_lights_glsl():
    from lucent.reference.lights import KINDS

    assert KINDS == {f"LIGHT_{kind}": code for kind, code in KIND_CODES.items()}


def test_lights_past_the_block_need_the_table():
    with pytest.raises(ValueError, match="light table"):
        pack_lights([_light("POINT", 1)] * (UNIFORM_LIGHTS_MAX + 1), (0.0, 0.0, 0.0))
    assert pack_lights([], (0.0, 0.0, 0.0)).reshape(-1, 4)[-1, 3] == 0.0
