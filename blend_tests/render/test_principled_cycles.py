"""Principled materials against Cycles with max bounces 0 (the materials issue's scene):
dielectrics at roughness 0.2 / 0.5 / 0.9, gold, steel and an emissive sphere under a point
light and a sun. Per sphere, mean |dY| / mean Y over its interior pixels.

A second set covers coat (weight, roughness, IOR, tint), Specular Tint with Specular IOR Level,
an F82-tinted metal, a half-metal and a smooth dielectric.

Targets: mean over the spheres <= 2 %, worst sphere <= 5 %. Measured with Cycles at 256 spp
(python scripts/materials_report.py): basic set Lucent 0.15 % mean, 0.21 % worst (EEVEE 3.2 %
/ 8.2 %); layered set Lucent 0.04 % / 0.08 % (EEVEE 6.8 % / 22 %).
The test renders Cycles at 128 spp (its light selection between the two lamps is the only
noise left) at a smaller size."""

import numpy as np
import pytest

from devkit import principled_scene as ps

MEAN_TARGET = 0.02
WORST_TARGET = 0.05


@pytest.mark.slow
@pytest.mark.parametrize("which", list(ps.SETS))
def test_principled_spheres_match_cycles(tmp_path, which):
    spheres = ps.SETS[which]
    cycles = ps.render_cycles(tmp_path, samples=128, size=(192, 44), spheres=spheres)
    lucent = ps.render_engine("LUCENT", tmp_path, size=(192, 44), spheres=spheres)
    names = list(spheres)
    index = ps.index_pass(cycles)
    masks = ps.sphere_masks(index, len(names))
    assert all(m.sum() >= 150 for m in masks.values())  # every sphere is compared
    errors = ps.per_sphere_errors(lucent["Combined"], cycles["Combined"], index, names)
    report = ", ".join(f"{k} {100 * v:.2f} %" for k, v in errors.items())
    assert np.mean(list(errors.values())) <= MEAN_TARGET, report
    assert max(errors.values()) <= WORST_TARGET, report
    if which != "basic":
        return
    # The metals are coloured by their base colour, and the emissive sphere glows.
    y = ps.luminance(lucent["Combined"])
    assert y[masks[names.index("emissive")]].min() > 1.0
    gold = lucent["Combined"][..., :3][masks[names.index("gold")]].mean(axis=0)
    assert gold[0] > gold[1] > gold[2]


@pytest.mark.slow
def test_glossy_highlights_of_a_large_light_match_cycles(tmp_path):
    """The basic spheres under a point light of radius 1 m (8.4 m away): the glossy lobes
    integrate the light's disc (Light Size Samples 4, turned over 8 AA samples, here all at
    the pixel centre as the reference is unfiltered). From the light's centre only this
    measured gold 9.7 %, mean 2.4 % (scripts/light_size_report.py)."""
    from devkit.render_io import render_passes

    spheres = ps.SPHERES
    size = (192, 44)
    cycles = ps.render_cycles(tmp_path, samples=128, size=size, spheres=spheres, light_radius=1.0)
    scene = ps.build_scene("LUCENT", size=size, spheres=spheres, light_radius=1.0)
    scene.lucent.aa_samples = 8
    scene.render.filter_size = 0.0
    lucent = render_passes(scene, tmp_path, "lucent_sized")
    names = list(spheres)
    errors = ps.per_sphere_errors(
        lucent["Combined"], cycles["Combined"], ps.index_pass(cycles), names
    )
    report = ", ".join(f"{k} {100 * v:.2f} %" for k, v in errors.items())
    assert np.mean(list(errors.values())) <= MEAN_TARGET, report
    assert max(errors.values()) <= 0.02, report


@pytest.mark.slow
@pytest.mark.parametrize(
    "area",
    [{"shape": "SQUARE", "size": 3.0}, {"shape": "RECTANGLE", "size": 4.0, "size_y": 0.5}],
    ids=["square_3m", "strip_4x0.5m"],
)
def test_glossy_lobes_under_an_area_light_match_cycles(area, tmp_path):
    """The basic spheres under one large area light 8.4 m away: the lobes integrated over the
    emitter (light points and lobe directions, multiple importance sampling; Light Size
    Samples 16 over 8 AA samples). Measured at 192 x 44: mean 0.58 / 0.51 %, gold 1.8 %
    (EEVEE 1.85 / 1.94 %, its steel 6.7 %); lit along Phi alone (Light Size Samples 1) gold
    was 34 %."""
    from devkit.render_io import render_passes

    size = (192, 44)
    cycles = ps.render_cycles(tmp_path, samples=256, size=size, area_light=area)
    scene = ps.build_scene("LUCENT", size=size, area_light=area)
    scene.lucent.aa_samples = 8
    scene.lucent.light_size_samples = 16
    scene.render.filter_size = 0.0
    lucent = render_passes(scene, tmp_path, "lucent_area")
    names = list(ps.SPHERES)
    errors = ps.per_sphere_errors(
        lucent["Combined"], cycles["Combined"], ps.index_pass(cycles), names
    )
    report = ", ".join(f"{k} {100 * v:.2f} %" for k, v in errors.items())
    assert np.mean(list(errors.values())) <= 0.01, report
    assert max(errors.values()) <= 0.03, report
