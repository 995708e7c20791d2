"""The sun taken out of a world's bake (lucent.core.world.world_sun), on synthetic
equirectangular maps: a threshold of 0 or a map below it changes nothing; the region is the
one connected to the brightest texel (across the longitude seam too), a second bright source
stays in the map; the clamped map plus the directional light light a diffuse surface exactly
as the whole map does wherever the surface sees the whole region. No bpy, no GPU
(blend_tests/render/test_world_sun.py renders it against Cycles)."""

import numpy as np
import pytest

from lucent.core.world.world_sun import COMPACT_SPREAD, extract_suns
from lucent.reference.world_light import (
    direction_to_equirectangular,
    irradiance_map,
    texel_directions,
    texel_solid_angles,
)

WIDTH, HEIGHT = 256, 128


def _sky(*sources, base=(0.4, 0.5, 0.6)):
    """A constant sky plus discs: (direction, angular radius in degrees, radiance rgb)."""
    dirs = texel_directions(WIDTH, HEIGHT)
    radiance = np.broadcast_to(np.asarray(base, np.float64), (HEIGHT, WIDTH, 3)).copy()
    for direction, radius, value in sources:
        d = np.asarray(direction, np.float64) / np.linalg.norm(direction)
        inside = dirs @ d > np.cos(np.radians(radius))
        radiance[inside] = value
    return radiance


SUN = ((0.5, -0.4, 0.6), 3.0, (800.0, 800.0, 800.0))
LAMP = ((-0.6, 0.5, 0.2), 1.6, (400.0, 370.0, 340.0))
GLOW = ((-0.3, -0.8, 0.4), 6.0, (30.0, 30.0, 30.0))  # broad: past COMPACT_SPREAD


@pytest.mark.parametrize("threshold", [0.0, 1000.0])
def test_nothing_taken_out_below_the_threshold(threshold):
    sky = _sky(SUN)
    suns, rest = extract_suns(sky, threshold)
    assert suns == []
    np.testing.assert_array_equal(rest, sky)


def test_a_region_with_next_to_no_light_stays_in_the_maps():
    """Past the threshold but under MIN_SHARE of the world's light: not worth a light."""
    sky = _sky(((0.1, 0.2, 0.9), 1.0, (50.0, 50.0, 50.0)))
    assert (sky == 50.0).any()
    suns, rest = extract_suns(sky, 10.0)
    assert suns == []
    np.testing.assert_array_equal(rest, sky)


def test_only_the_brightest_region_becomes_the_sun():
    sky = _sky(SUN, LAMP)
    (sun,), rest = extract_suns(sky, 10.0)
    inside = sky.max(axis=-1) == 800.0
    omega = texel_solid_angles(WIDTH, HEIGHT)[inside]
    dirs = texel_directions(WIDTH, HEIGHT)[inside]
    centroid = omega @ dirs / np.linalg.norm(omega @ dirs)  # the disc's texels' mean direction
    np.testing.assert_allclose(sun.direction, centroid, atol=1e-12)
    d = np.asarray(SUN[0]) / np.linalg.norm(SUN[0])
    assert np.degrees(np.arccos(min(1.0, sun.direction @ d))) < 0.5  # 1.4-degree texels
    lamp = texel_directions(WIDTH, HEIGHT) @ (np.asarray(LAMP[0]) / np.linalg.norm(LAMP[0]))
    lamp = lamp > np.cos(np.radians(LAMP[1]))
    np.testing.assert_array_equal(rest[lamp], sky[lamp])  # the lamp stays in the maps
    assert rest.max() == pytest.approx(400.0)  # ... the sun's texels are at the threshold
    np.testing.assert_allclose(rest[inside], 10.0)
    # The light's irradiance is the excess the region had: (800 - 10) over its solid angle.
    cos = dirs @ sun.direction
    np.testing.assert_allclose(sun.irradiance, 790.0 * (omega * cos).sum(), rtol=1e-12)
    assert sun.texels == inside.sum() and sun.solid_angle == pytest.approx(omega.sum())
    assert 0.0 < sun.spread < np.radians(SUN[1])


def test_a_region_across_the_seam_is_one():
    """A sun at u = 0 (the -X direction) is split between the map's first and last columns."""
    sky = _sky(((-1.0, 0.0, 0.3), 3.0, (500.0, 400.0, 300.0)))
    u = direction_to_equirectangular(np.array([-1.0, 0.0, 0.3]))[0]
    assert min(u, 1.0 - u) < 1e-9
    (sun,), rest = extract_suns(sky, 5.0)
    assert rest.max() <= 5.0 + 1e-12  # both halves taken out
    assert sun.direction[0] < -0.95 and abs(sun.direction[1]) < 1e-9


def test_diffuse_light_is_unchanged_where_the_whole_region_is_seen():
    """E(n) of the whole map = E(n) of the clamped map + irradiance x max(n . sun, 0), to
    float64 rounding, for normals with the whole sun above their horizon (> 3 deg + a texel)."""
    sky = _sky(SUN)
    (sun,), rest = extract_suns(sky, 10.0)
    normals = texel_directions(32, 16).reshape(-1, 3)
    before = irradiance_map(sky, 32, 16).reshape(-1, 3)
    after = irradiance_map(rest, 32, 16).reshape(-1, 3)
    after += sun.irradiance * np.maximum(normals @ sun.direction, 0.0)[:, None]
    sees_all = normals @ sun.direction > np.sin(np.radians(3.0 + 1.5))
    np.testing.assert_allclose(after[sees_all], before[sees_all], rtol=1e-10)


def test_the_brightest_regions_in_order():
    """Two lights: the sun, then the lamp; the map keeps neither's excess, and the diffuse
    light is unchanged where both are seen whole."""
    sky = _sky(SUN, LAMP)
    suns, rest = extract_suns(sky, 10.0, count=3)
    assert len(suns) == 2 and suns[0].irradiance[0] > suns[1].irradiance[0] > 0.0
    assert rest.max() <= 10.0 + 1e-12
    normals = texel_directions(32, 16).reshape(-1, 3)
    before = irradiance_map(sky, 32, 16).reshape(-1, 3)
    after = irradiance_map(rest, 32, 16).reshape(-1, 3)
    for sun in suns:
        after += sun.irradiance * np.maximum(normals @ sun.direction, 0.0)[:, None]
    margin = np.sin(np.radians(3.0 + 1.5))
    sees_all = np.all(normals @ np.array([s.direction for s in suns]).T > margin, axis=1)
    assert sees_all.sum() > 50
    np.testing.assert_allclose(after[sees_all], before[sees_all], rtol=1e-10)


def test_broad_regions_past_the_first_stay_in_the_maps():
    sky = _sky(SUN, GLOW)
    suns, rest = extract_suns(sky, 10.0, count=4)
    assert len(suns) == 1 and suns[0].irradiance[0] > 1.0  # the sun alone
    glow = sky[..., 0] == 30.0
    np.testing.assert_array_equal(rest[glow], sky[glow])
    # The brightest texel's region is the sun however wide, while concentrated (as EEVEE's).
    (glow_sun,), _ = extract_suns(_sky(GLOW), 10.0, count=4)
    assert glow_sun.spread > COMPACT_SPREAD


def test_a_coloured_sun_keeps_its_colour_and_the_map_its_hue():
    sky = _sky(((0.2, 0.7, 0.5), 2.0, (900.0, 450.0, 90.0)))
    (sun,), rest = extract_suns(sky, 20.0)
    np.testing.assert_allclose(sun.irradiance / sun.irradiance[0], [1.0, 0.5, 0.1], rtol=1e-9)
    inside = sky[..., 0] == 900.0
    np.testing.assert_allclose(rest[inside], [[20.0, 10.0, 2.0]] * int(inside.sum()))
    assert np.all(np.isfinite(rest)) and sun.spread > 0.0


@pytest.mark.parametrize(
    "bright",
    [
        np.ones((HEIGHT, WIDTH), bool),  # the whole sky past the threshold
        texel_directions(WIDTH, HEIGHT)[..., 2] > 0.0,  # the upper hemisphere
    ],
)
def test_broad_bright_light_stays_in_the_maps(bright):
    """A region no surface sees whole would lose light as a sun (a light along S is exact only
    where the whole region is above the surface): it stays in the maps, unchanged."""
    sky = np.where(bright[..., None], 2.0, 0.5) * np.ones((HEIGHT, WIDTH, 3))
    suns, rest = extract_suns(sky, 1.0, count=4)
    assert suns == []
    np.testing.assert_array_equal(rest, sky)


def test_a_big_bake_finds_the_sun_texel_for_texel():
    """A 2048 x 1024 bake (sampled lobes of a 2K HDRI): every texel of the sun's disc and no
    other is taken out."""
    big_w, big_h = 2048, 1024
    dirs = texel_directions(big_w, big_h)
    d = np.asarray(SUN[0]) / np.linalg.norm(SUN[0])
    sky = np.full((big_h, big_w, 3), 0.5)
    sky[dirs @ d > np.cos(np.radians(1.0))] = 900.0
    (sun,), rest = extract_suns(sky, 10.0)
    assert rest.max() <= 10.0 + 1e-12
    inside = sky[..., 0] == 900.0
    omega = texel_solid_angles(big_w, big_h)[inside]
    np.testing.assert_allclose(sun.solid_angle, omega.sum(), rtol=1e-12)
