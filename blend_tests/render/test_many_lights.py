"""Frames with many lights (core/light_table.py): past the light block's 64 the lights come
from the light table, each with a reach from the light threshold, culled by the light grid.

Against float64: a Lambert floor under 200 point lights seen from above, each pixel the sum
of every light's exact irradiance times its window (reference/lights.py light_reach_window):
the grid's frame, the unculled one (bit for bit the grid's) and the frame with threshold 0
(no reach: Cycles' sum). The table carries shadows and every light kind: 64 lights from the
block and the same lights and one more from the table render alike."""

import math
from dataclasses import replace
from types import SimpleNamespace

import bpy
import numpy as np
import pytest

from devkit.builders import (
    add_camera,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    empty_scene,
)
from devkit.panels import PanelRecorder
from devkit.render_io import render_passes
from lucent.core import limits
from lucent.core.light_table import cached_light_plan, light_reach, reach_sq
from lucent.reference.lights import light_far_field, light_reach_window, light_sample
from lucent.snapshot import SnapshotBuilder
from lucent.snapshot.builder import render_settings

ALBEDO = 0.8
EXTENT = 8.0


def _floor_under_lights(scene, count, size, seed=2):
    add_plane(size=14.0, material=diffuse_material(color=(ALBEDO,) * 3))
    rng = np.random.default_rng(seed)
    for i in range(count):
        x, y = rng.uniform(-6.5, 6.5, 2)
        add_light(
            "POINT",
            energy=float(rng.uniform(2.0, 20.0)),
            location=(x, y, float(rng.uniform(0.3, 1.5))),
            color=tuple(rng.uniform(0.3, 1.0, 3)),
            name=f"L{i}",
            use_shadow=False,
            shadow_soft_size=0.0,
        )
    add_camera(location=(0, 0, 10), ortho_scale=EXTENT)
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.lucent.aa_samples = 1


def _float64_floor(scene, size, threshold, far_field=True):
    """Each pixel centre's radiance on the floor: ALBEDO / pi times the lights' irradiance,
    each times its window at `threshold` (0: every light whole), plus what the window culls
    as the light grid's far field (lights_data.glsl light_far_field, its twin) unless not
    `far_field`."""
    snapshot = SnapshotBuilder().build(bpy.context.evaluated_depsgraph_get())
    settings = replace(render_settings(scene, bpy.context.view_layer), light_threshold=threshold)
    plan = cached_light_plan(snapshot, settings)
    lights = snapshot.lights
    reach = reach_sq(plan.reach) if plan.table else reach_sq(light_reach(lights, 0.0, False))
    centres = (np.arange(size) + 0.5) / size * EXTENT - EXTENT / 2
    x, y = np.meshgrid(centres, -centres)  # image rows go down, world y up
    P = np.stack([x, y, np.zeros_like(x)], axis=-1)
    total = np.zeros((size, size, 3))
    for light, r2 in zip(lights, reach, strict=True):
        s = light_sample(0, light.position, light.axis, 0.0, light.intensity, (-1, 0), np.eye(3), P)
        cosine = np.maximum(s.L[..., 2], 0.0)
        total += s.irradiance * (cosine * light_reach_window(r2, light.position, P))[..., None]
    if far_field and plan.far is not None:
        far = plan.far
        total += light_far_field(far.texels, far.origin, far.cell, far.dims, P, (0.0, 0.0, 1.0))
    return ALBEDO / math.pi * total


def test_two_hundred_lights_culled_match_float64_and_the_unculled_frame(scene, tmp_path):
    size = 64
    _floor_under_lights(scene, 200, size)
    assert scene.eevee.light_threshold == pytest.approx(0.01)  # Blender's default, as EEVEE
    culled = render_passes(scene, tmp_path, "grid")["Combined"][..., :3]
    scene.lucent.light_culling = "NONE"
    unculled = render_passes(scene, tmp_path, "none")["Combined"][..., :3]
    np.testing.assert_array_equal(culled, unculled)  # the grid skips only what adds nothing
    expected = _float64_floor(scene, size, 0.01)
    np.testing.assert_allclose(culled, expected, rtol=2e-4, atol=1e-6)
    scene.lucent.light_culling = "GRID"
    scene.eevee.light_threshold = 0.0
    exact = render_passes(scene, tmp_path, "exact")["Combined"][..., :3]
    np.testing.assert_allclose(exact, _float64_floor(scene, size, 0.0), rtol=2e-4, atol=1e-6)
    # What the threshold costs against every light whole: without the far field the lights'
    # cut tails (11.5 % of the light); with it, the far field's own approximation (0.14 %).
    lost = 1.0 - _float64_floor(scene, size, 0.01, far_field=False).mean() / exact.mean()
    error = np.abs(culled - exact).mean() / exact.mean()
    print(f"threshold 0.01: {100 * lost:.2f} % cut, {100 * error:.2f} % error with the far field")
    assert lost > 0.05 and error < 0.005


def test_four_thousand_lights_render(scene, tmp_path):
    _floor_under_lights(scene, 4096, 32)
    rgb = render_passes(scene, tmp_path, "many")["Combined"]
    assert np.isfinite(rgb).all() and rgb[..., :3].mean() > 0.0


def _mixed_lights(scene, extra):
    """A sphere on a floor under a shadowed sun, spot and point light, an area light and dim
    unshadowed points up to the light block's 64, and `extra` lights of no energy."""
    add_plane(size=10.0, material=diffuse_material(color=(ALBEDO,) * 3))
    add_sphere(radius=0.8, location=(0, 0, 0.8), material=diffuse_material("S", (0.4, 0.6, 0.9)))
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3), name="Sun")
    add_light("SPOT", energy=300.0, location=(2, -2, 4), rotation=(0.6, 0.0, 0.8), name="Spot")
    add_light("POINT", energy=200.0, location=(-2, 1, 3), name="Point")
    area = add_light("AREA", energy=80.0, location=(1, 2, 2.5), rotation=(0.4, 0, 0), name="Area")
    area.data.size = 1.0
    rng = np.random.default_rng(4)
    for i in range(limits.UNIFORM_LIGHTS_MAX - 4):
        x, y = rng.uniform(-4, 4, 2)
        add_light("POINT", energy=3.0, location=(x, y, 1.0), name=f"D{i}", use_shadow=False)
    for i in range(extra):
        add_light("POINT", energy=0.0, location=(9, 9, 9), name=f"Z{i}", use_shadow=False)
    add_camera(location=(0, -7, 6), rotation=(math.radians(50), 0, 0))
    scene.render.resolution_x = scene.render.resolution_y = 64
    scene.lucent.aa_samples = 2
    scene.eevee.light_threshold = 0.0  # every light whole: the block's frame


def test_the_table_renders_the_blocks_lights_and_shadows_alike(tmp_path):
    block_scene = empty_scene()
    _mixed_lights(block_scene, 0)
    block = render_passes(block_scene, tmp_path, "block")["Combined"]
    table_scene = empty_scene()
    _mixed_lights(table_scene, 1)
    assert len([o for o in table_scene.objects if o.type == "LIGHT"]) > limits.UNIFORM_LIGHTS_MAX
    table = render_passes(table_scene, tmp_path, "table")["Combined"]
    shadowed = block[..., :3].min(axis=-1) < 0.5 * np.median(block[..., :3])
    assert shadowed.any()  # the maps are in both frames
    np.testing.assert_allclose(table, block, rtol=1e-5, atol=1e-6)


def test_a_custom_distance_ends_a_light_in_any_frame(scene, tmp_path):
    add_plane(size=14.0, material=diffuse_material(color=(ALBEDO,) * 3))
    light = add_light("POINT", energy=50.0, location=(0, 0, 0.5), use_shadow=False)
    light.data.shadow_soft_size = 0.0
    light.data.use_custom_distance = True
    light.data.cutoff_distance = 2.0
    add_camera(location=(0, 0, 10), ortho_scale=EXTENT)
    scene.lucent.aa_samples = 1
    rgb = render_passes(scene, tmp_path, "custom")["Combined"][..., :3]
    np.testing.assert_allclose(rgb, _float64_floor(scene, 64, 0.0), rtol=2e-4, atol=1e-6)
    centres = (np.arange(64) + 0.5) / 64 * EXTENT - EXTENT / 2
    far = np.hypot(*np.meshgrid(centres, centres)) > 2.0
    assert (rgb[far] == 0.0).all() and (rgb[~far] > 0.0).any()


def test_lights_panel_draws_what_lucent_reads():
    import lucent.ui as ui

    scene = empty_scene(8, 8)
    body = []
    ui.LUCENT_PT_lights.draw(
        SimpleNamespace(layout=PanelRecorder(body)), SimpleNamespace(scene=scene)
    )
    assert body[:2] == ["light_threshold", "light_culling"]
    assert "LUCENT" in bpy.types.DATA_PT_EEVEE_light_distance.COMPAT_ENGINES
