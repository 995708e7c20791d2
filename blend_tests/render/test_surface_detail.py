"""Surface detail against Cycles (issue 10): a Displacement that Cycles moves for real
(Displacement Only) drawn by parallax occlusion mapping on the flat mesh, with the relief's
own shadows (devkit/relief_scene.py); a zero Scale is the flat surface exactly; grazing views
stay finite."""

import math

import numpy as np
import pytest

from devkit.comparison_scene import setup_cycles
from devkit.relief_scene import build
from devkit.render_io import render_passes

LUMA = np.array([0.2126, 0.7152, 0.0722])


def _lucent(folder, name, method="DISPLACEMENT", **kw):
    scene = build("LUCENT", method, **kw)
    scene.lucent.aa_samples = 8
    scene.render.filter_size = 0.0
    return scene, render_passes(scene, folder, name)["Combined"]


def _errors_by_setting(folder, setting, values, aa_samples, **scene):
    """{value: mean |dY| / mean Y against Cycles' displaced grid (64 spp)} with the relief's
    material.lucent `setting` at each value."""
    cycles = render_passes(setup_cycles(build("CYCLES", **scene), 64), folder, "cycles")
    reference = cycles["Combined"][..., :3] @ LUMA
    errors = {}
    for value in values:
        lucent = build("LUCENT", **scene)
        lucent.lucent.aa_samples = aa_samples
        lucent.render.filter_size = 0.0
        setattr(lucent.objects["Plane"].data.materials[0].lucent, setting, value)
        image = render_passes(lucent, folder, value)["Combined"][..., :3] @ LUMA
        errors[value] = float(np.abs(image - reference).mean() / reference.mean())
    return errors


@pytest.mark.slow
def test_parallax_occlusion_puts_the_relief_where_cycles_displaces_it(tmp_path):
    """Mean |dY| / mean Y against Cycles' displaced 256 x 256 grid (64 spp): measured POM
    with its self-shadows 5.7 % (7.6 % without them), the same offset as a bump (Bump Only)
    15.4 %. What is left: the relief's silhouette at the plane's edge."""
    cycles = render_passes(setup_cycles(build("CYCLES"), 64), tmp_path, "cycles")["Combined"]
    reference = cycles[..., :3] @ LUMA

    def error(image):
        return float(np.abs(image[..., :3] @ LUMA - reference).mean() / reference.mean())

    _s, pom = _lucent(tmp_path, "pom")
    _s, bump = _lucent(tmp_path, "bump", method="BUMP")
    print(f"POM {100 * error(pom):.1f} %, bump {100 * error(bump):.1f} %")
    assert error(pom) < 0.08 and error(pom) < 0.5 * error(bump)
    assert np.all(np.isfinite(pom))


@pytest.mark.slow
def test_surface_mapping_chooses_how_the_displacement_is_drawn(tmp_path):
    """Material > Settings > Surface Mapping on the same scene: None ignores the output (as
    before Lucent read it), Bump and Parallax (thesis 7.1.4, one lookup) lie between, POM is
    what Auto picks for Displacement Only. Measured 61.5 / 15.4 / 14.9 / 5.7 %."""
    modes = ("NONE", "BUMP", "PARALLAX", "POM", "AUTO")
    errors = _errors_by_setting(tmp_path, "surface_mapping", modes, aa_samples=4)
    print({k: f"{100 * v:.1f} %" for k, v in errors.items()})
    assert errors["AUTO"] == errors["POM"]
    assert errors["POM"] < errors["BUMP"] < errors["NONE"]
    assert errors["POM"] < errors["PARALLAX"] < errors["NONE"]


@pytest.mark.slow
def test_soft_self_shadows_follow_the_suns_angle(tmp_path):
    """A 10 degree sun: Self-Shadows Soft (the share of its disc above the relief's horizon)
    against Hard, Cycles' displaced grid the reference. Measured 5.8 % against 7.2 % (none:
    7.6 %)."""
    errors = _errors_by_setting(
        tmp_path, "parallax_self_shadows", ("HARD", "SOFT"), aa_samples=8, sun_angle=10.0
    )
    print({k: f"{100 * v:.2f} %" for k, v in errors.items()})
    assert errors["SOFT"] < 0.9 * errors["HARD"] and errors["SOFT"] < 0.07


def test_a_zero_scale_is_the_flat_surface(tmp_path):
    scene, _image = _lucent(tmp_path, "setup")
    scene.lucent.aa_samples = 2
    material = scene.objects["Plane"].data.materials[0]
    material.node_tree.nodes["Displacement"].inputs["Scale"].default_value = 0.0
    flat_scale = render_passes(scene, tmp_path, "zero")["Combined"]
    output = material.node_tree.nodes["Material Output"].inputs["Displacement"]
    material.node_tree.links.remove(output.links[0])
    flat = render_passes(scene, tmp_path, "flat")["Combined"]
    np.testing.assert_allclose(flat_scale, flat, rtol=1e-5, atol=1e-6)


def test_grazing_views_stay_finite(tmp_path):
    scene, _image = _lucent(tmp_path, "setup", size=(64, 48))
    camera = scene.camera
    camera.location = (0.0, -3.0, 0.06)
    camera.rotation_euler = (math.radians(89.0), 0.0, 0.0)
    scene.lucent.aa_samples = 2
    image = render_passes(scene, tmp_path, "grazing")["Combined"]
    assert np.all(np.isfinite(image)) and image[..., 3].max() == 1.0
