"""Instancing: 300 collection instances of a sphere drawn in instanced draws give the frame
of one draw per instance, bit for bit, with shadow maps, the world's occlusion and a mirrored
and a flattened instance among them, in a few draw calls."""

import json
import math

import numpy as np

from devkit.builders import (
    add_camera,
    add_collection_instances,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    set_world_color,
)
from devkit.render_io import render_passes
from lucent.final_render import free_final_renderer


def _scattered_spheres(scene, count, seed=3):
    add_plane(size=30.0, material=diffuse_material("Floor", (0.8, 0.8, 0.8)))
    sphere = add_sphere(radius=0.3, location=(0, 0, 0.3), material=diffuse_material("S"))
    rng = np.random.default_rng(seed)
    transforms = [
        ((*rng.uniform(-10, 10, 2), 0.0), tuple(rng.uniform(0, math.pi, 3)), (s, s, s))
        for s in rng.uniform(0.5, 1.5, count)
    ]
    transforms[0] = ((0.0, -6.0, 0.0), (0.0, 0.0, 0.0), (-1.0, 1.0, 1.0))  # mirrored
    transforms[1] = ((1.0, -6.0, 0.0), (0.0, 0.0, 0.0), (1.0, 1.0, 0.0))  # flattened
    add_collection_instances(sphere, transforms)
    add_light("SUN", energy=3.0, rotation=(0.6, 0.2, 0.4))
    add_light("POINT", energy=400.0, location=(2.0, -2.0, 4.0))
    add_camera(location=(0, -18, 12), rotation=(math.radians(55), 0, 0))
    set_world_color(scene, (0.3, 0.3, 0.3))
    scene.lucent.world_occlusion = True
    scene.render.resolution_x, scene.render.resolution_y = 96, 64
    scene.lucent.aa_samples = 2


def _draw_calls(tmp_path):
    return [json.loads(line) for line in (tmp_path / "stats.jsonl").read_text().splitlines()][-1][
        "draw_calls"
    ]


def test_instanced_draws_render_the_frame_of_single_draws(scene, tmp_path, monkeypatch):
    monkeypatch.setenv("LUCENT_STATS", str(tmp_path / "stats.jsonl"))
    _scattered_spheres(scene, 300)
    free_final_renderer()  # the shadow maps and sky maps drawn anew by each
    instanced = render_passes(scene, tmp_path, "instanced")["Combined"]
    instanced_calls = _draw_calls(tmp_path)
    scene.lucent.use_instancing = False
    free_final_renderer()
    single = render_passes(scene, tmp_path, "single")["Combined"]
    single_calls = _draw_calls(tmp_path)
    assert np.isfinite(instanced).all()
    np.testing.assert_array_equal(instanced, single)
    # 300 spheres in 128-instance blocks in each pass that draws them (shadow and sky maps,
    # the occlusion's depth, the samples).
    print(f"draw calls: {instanced_calls} instanced, {single_calls} single")
    assert instanced_calls * 20 < single_calls
