"""Lucent's direct lighting of Lambert surfaces against Cycles with max bounces 0.

Target (the foundation issue): mean relative error <= 0.2 %, p95 <= 0.8 % on lit pixels away
from edges. Each case renders one small scene (a Lambert ground plane, a smooth sphere and a
flat-shaded cube) with Cycles and with Lucent from the same camera at the same resolution.

The comparison is made fair by sampling the same points: Lucent with aa_samples = 1 shades
the pixel centres only, and Cycles with a 0.01 px Gaussian pixel filter does too, so the only
remaining noise is Cycles' light sampling (none for a point, spot or sun of zero size; a soft
point light and the world need more samples). `test_matches_cycles_with_aa_filter` compares
the default 8 AA samples against Cycles' Blackman-Harris filter (64 spp) instead.

"Lit pixels away from edges" is derived from the Cycles render itself (`comparison_mask`):
silhouettes from jumps in its Depth pass, creases from its Normal pass, terminators and cone
edges from where its Combined pass falls below 5 % of the bright pixels; every such edge is
grown by 2 px before the comparison.

scripts/accuracy_report.py reuses these scenes at a larger size; docs/ACCURACY.md has figures.
"""

import numpy as np
import pytest

from devkit.builders import degrees
from devkit.comparison_scene import (
    AREA_CASES,
    LIGHT_CASES,
    WORLD,
    compared_per_object,
    comparison_mask,
    dilate,
    normal_pass,
    relative_error_stats,
    render_cycles,
    render_lucent,
)

MEAN_TARGET = 0.002
P95_TARGET = 0.008


def assert_targets(stats, what, min_pixels=300):
    assert stats["pixels"] >= min_pixels, f"{what}: only {stats['pixels']} pixels compared"
    message = (
        f"{what}: mean {100 * stats['mean']:.3f} % (target {100 * MEAN_TARGET:.1f} %), "
        f"p95 {100 * stats['p95']:.3f} % (target {100 * P95_TARGET:.1f} %), "
        f"max {100 * stats['max']:.3f} % over {stats['pixels']} px"
    )
    assert stats["mean"] <= MEAN_TARGET and stats["p95"] <= P95_TARGET, message


# -- tests -----------------------------------------------------------------------------------


DIRECT_CASES = {**LIGHT_CASES, **AREA_CASES}


@pytest.mark.slow
@pytest.mark.parametrize("case", list(DIRECT_CASES))
def test_direct_light_matches_cycles(case, tmp_path):
    """Every light type, and area lights of every shape (near: receivers within one size of
    them, tilted so the horizon cuts them, scaled), which Lucent integrates exactly: before, as
    a cos-weighted point at the centre, the near square was 24 % off (docs/ACCURACY.md)."""
    light, samples = DIRECT_CASES[case]
    cycles = render_cycles(tmp_path, samples, light=light)
    lucent = render_lucent(tmp_path, aa_samples=1, light=light)
    mask = comparison_mask(cycles["Combined"], cycles["Depth"], normal_pass(cycles))
    # The mask must reach the sphere and the cube, not only the ground.
    for name, count in compared_per_object(cycles, mask).items():
        assert count >= 20, f"{case}: only {count} {name} pixels compared"
    assert_targets(relative_error_stats(lucent["Combined"], cycles["Combined"], mask), case)
    # Same camera, same pixel centres: the Z passes agree too.
    depth_error = np.abs(lucent["Depth"][mask] / cycles["Depth"][mask] - 1.0)
    assert depth_error.max() < 1e-4


@pytest.mark.slow
def test_world_ambient_matches_cycles(tmp_path):
    """No lights: a uniform world of colour C and strength s lights a convex Lambert object
    with albedo * C * s, which Cycles reaches by sampling the world (hence the samples)."""
    cycles = render_cycles(tmp_path, 64, world=WORLD, objects="sphere")
    lucent = render_lucent(tmp_path, aa_samples=1, world=WORLD, objects="sphere")
    mask = comparison_mask(cycles["Combined"], cycles["Depth"], normal_pass(cycles))
    assert_targets(relative_error_stats(lucent["Combined"], cycles["Combined"], mask), "world", 200)
    expected = np.array([0.5, 0.6, 0.7]) * np.array(WORLD[0]) * WORLD[1]
    np.testing.assert_allclose(lucent["Combined"][mask][:, :3].mean(axis=0), expected, rtol=1e-4)


@pytest.mark.slow
@pytest.mark.parametrize("case", list(LIGHT_CASES))
def test_matches_cycles_with_aa_filter(case, tmp_path):
    """Lucent's default 8 AA samples against Cycles' Blackman-Harris pixel filter of the same
    scene.render.filter_size (1.5 px radius) at 64 spp. Lit pixels are those of the
    pixel-centre Cycles render; what remains is mostly Cycles' sub-pixel noise."""
    light, samples = LIGHT_CASES[case]
    cycles_point = render_cycles(tmp_path, samples, light=light)
    mask = comparison_mask(
        cycles_point["Combined"], cycles_point["Depth"], normal_pass(cycles_point)
    )
    cycles = render_cycles(tmp_path, 64, pixel_filter="BLACKMAN_HARRIS", light=light)
    lucent = render_lucent(tmp_path, aa_samples=8, light=light)
    assert_targets(
        relative_error_stats(lucent["Combined"], cycles["Combined"], mask), f"{case}, 8 AA"
    )


SPOT_WITH_RADIUS = {**LIGHT_CASES["spot"][0], "shadow_soft_size": 0.2}


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason=(
        "shaders/lights.glsl evaluates the spot cone along the direction from the light's "
        "centre; Cycles (kernel/light/spot.h) evaluates it per sample on the light's disc "
        "(radius r), which blurs the cone edge over an angle of about r / d. Inside the cone "
        "they agree; measured with the blend region: mean 3.1 %, p95 13 % for r = 0.2 m. A fix "
        "must change the float64 twin (addon/reference/lights.py) with the shader"
    ),
)
def test_spot_with_radius_matches_cycles(tmp_path):
    cycles = render_cycles(tmp_path, 128, light=SPOT_WITH_RADIUS)
    lucent = render_lucent(tmp_path, aa_samples=1, light=SPOT_WITH_RADIUS)
    mask = comparison_mask(cycles["Combined"], cycles["Depth"], normal_pass(cycles))
    stats = relative_error_stats(lucent["Combined"], cycles["Combined"], mask)
    assert_targets(stats, "spot with radius 0.2")


@pytest.mark.slow
@pytest.mark.parametrize("case", ["point", "sun", "spot"])
def test_direct_light_with_shadows_matches_cycles(case, tmp_path):
    """The same agreement with shadows on (hard: radius 0 lights, Lucent's default shadow map
    size and PCF): lit pixels away from edges meet the targets, and pixels Cycles leaves in
    shadow, away from its shadow edges, are dark in Lucent too."""
    light, samples = LIGHT_CASES[case]
    if case == "sun":  # lower, from the side, so its shadows fall where the camera sees them
        light = {**light, "rotation": degrees(55, 0, -50)}
    cycles = render_cycles(tmp_path, samples, light=light, shadows=True)
    lucent = render_lucent(tmp_path, aa_samples=1, light=light, shadows=True)
    reference = cycles["Combined"]
    mask = comparison_mask(reference, cycles["Depth"], normal_pass(cycles))
    assert_targets(relative_error_stats(lucent["Combined"], reference, mask), f"{case} shadowed")
    brightness = reference[..., :3].sum(axis=-1)
    hit = cycles["Depth"] < 1.0e9
    bright = np.percentile(brightness[hit], 99.0)
    dark = hit & (brightness <= 1e-4 * bright)
    dark_core = dark & ~dilate(~dark, 2)
    assert dark_core.sum() > 100, f"{case}: no shadow to compare"
    lucent_brightness = lucent["Combined"][..., :3].sum(axis=-1)
    wrong = dark_core & (lucent_brightness > 0.01 * bright)
    assert wrong.sum() <= 0.0005 * hit.sum(), f"{case}: {wrong.sum()} shadow pixels lit"
