"""The Shadow pass (issue 13; EEVEE's, Cycles has none): the lights' diffuse light with their
shadows over the same without, per channel, averaged; 1 where nothing is hit. Against its
analytic values and EEVEE's own pass."""

import math

import bpy
import numpy as np
import pytest

from devkit.builders import (
    EEVEE,
    add_camera,
    add_cube,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
)
from devkit.image_masks import dilate
from devkit.render_io import render_passes
from lucent.reference.shadow_math import shadow_pass_value


def _two_suns_scene(engine, blue=False):
    """A tower on a floor seen from above, the floor's edge in view (the background around
    it); two suns 45 deg from the zenith 30 deg apart, strengths 3 and 1 (the second blue where `blue`),
    so the floor has four kinds of pixels: lit by both, each one's shadow, both's."""
    scene = empty_scene(64, 64, engine=engine)
    add_plane(size=12.0, material=diffuse_material("Floor", (0.8, 0.8, 0.8)))
    tower = add_cube(size=2.0, location=(0.0, 0.0, 2.0), material=diffuse_material("Cube"))
    tower.scale.z = 2.0  # 4 m tall: shadows 4 m long
    add_light("SUN", energy=3.0, rotation=(0.0, math.radians(45), 0.0), angle=0.0)
    color = (0.0, 0.0, 1.0) if blue else (1.0, 1.0, 1.0)
    second = (0.0, math.radians(45), math.radians(30))  # the first turned 30 deg about z
    add_light("SUN", energy=1.0, rotation=second, angle=0.0, color=color)
    add_camera(location=(0.0, 0.0, 10.0), ortho_scale=14.0)
    scene.view_layers[0].use_pass_shadow = True
    scene.render.filter_size = 0.0
    scene.lucent.aa_samples = 1
    if engine != "LUCENT":
        scene.eevee.taa_render_samples = 1
    return scene


def _expected(blue):
    """{kind of pixel: value}: the twin over the suns' irradiances (both at 45 deg: 3 and 1
    times the same cosine)."""
    a, b = np.full(3, 3.0), np.array([0.0, 0.0, 1.0]) if blue else np.ones(3)
    both = a + b
    return {
        "lit": float(shadow_pass_value(both, both)),
        "in the first's shadow": float(shadow_pass_value(b, both)),
        "in the second's shadow": float(shadow_pass_value(a, both)),
        "in both": float(shadow_pass_value(np.zeros(3), both)),
    }


@pytest.mark.parametrize("blue", [False, True], ids=["white", "blue"])
def test_the_shadow_pass_is_the_share_of_light_the_shadows_let_through(tmp_path, blue):
    shadow = render_passes(_two_suns_scene("LUCENT", blue), tmp_path, "lucent")["Shadow"]
    assert shadow.shape == (64, 64, 3)
    assert np.array_equal(shadow[..., 0], shadow[..., 2])  # grey
    values = shadow[..., 0]
    expected = _expected(blue)
    for kind, value in expected.items():
        count = int((np.abs(values - value) < 1e-5).sum())
        print(f"{kind}: {value:.4f}, {count} pixels")
        assert count > 40, kind
    assert values[0, 0] == 1.0 and values[-1, -1] == 1.0  # the background
    # Every pixel is one of the four kinds, or an edge's pixel centre between them.
    lone = np.min([np.abs(values - v) for v in expected.values()], axis=0) > 1e-5
    assert lone.mean() < 0.02


@pytest.mark.slow
def test_the_shadow_pass_matches_eevee(tmp_path):
    # EEVEE first: an EEVEE render between a Lucent render and the next GPU probe
    # (devkit/gpu_probe.py) made that probe's first run compute wrong values (measured: the
    # shadow-maths twin 1.8 off, right when run again; cause not found). Lucent's own frames
    # after Lucent, EEVEE stayed bit for bit the same, new shader variants included.
    theirs = render_passes(_two_suns_scene(EEVEE, blue=True), tmp_path, "eevee")["Shadow"]
    ours = render_passes(_two_suns_scene("LUCENT", blue=True), tmp_path, "lucent")["Shadow"]
    # Away from the shadows' outlines (the two engines' maps differ by a texel there).
    edges = np.zeros((64, 64), bool)
    for axis in (0, 1):
        step = np.abs(np.diff(theirs[..., 0], axis=axis)) > 1e-3
        pad = [(0, 0), (0, 0)]
        pad[axis] = (0, 1)
        edges |= np.pad(step, pad) | np.pad(step, [(p[1], p[0]) for p in pad])
    inside = ~dilate(edges, 1)
    assert inside.sum() > 2500
    error = np.abs(ours[..., 0] - theirs[..., 0])[inside]
    print(f"Shadow against EEVEE: max {error.max():.2e} over {inside.sum()} pixels")
    assert error.max() < 2e-3  # EEVEE stores each sample at half precision


def test_a_shadow_pass_nobody_asked_for_costs_no_output():
    """Asked for, the pass is one more output of the colour variant; not asked for, none."""
    from lucent.core.passes import written_material_passes

    assert written_material_passes(("depth", "shadow")) == ("shadow",)
    every = ("diffuse_color", "emission", "diffuse_direct", "glossy_color", "glossy_direct")
    # Six are one more than a framebuffer takes beside the colour: Shadow is left out.
    assert written_material_passes((*every, "shadow")) == every
    assert bpy.types.ViewLayer.bl_rna.properties.get("use_pass_shadow") is not None


def test_six_material_passes_leave_shadow_out_with_a_warning(tmp_path, capsys):
    scene = _two_suns_scene("LUCENT")
    layer = scene.view_layers[0]
    for flag in ("diffuse_color", "emit", "diffuse_direct", "glossy_color", "glossy_direct"):
        setattr(layer, f"use_pass_{flag}", True)
    passes = render_passes(scene, tmp_path, "six")
    assert "Shadow" not in passes and any(name.startswith("Gloss") for name in passes)
    assert "left out: shadow" in capsys.readouterr().out
