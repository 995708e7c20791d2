"""Shading decoupled from anti-aliasing (issue 12 point 2; lucent/core/surface/
decoupled_plan.py): each sample's coverage is the per-sample frame's, so surfaces of one
flat colour each give the per-sample frame; on shaded surfaces its error against a
many-sample frame stays near the per-sample frame's; it is not used where it would not be
exact in its kind (a lens)."""

import json
import math

import numpy as np

from devkit.builders import (
    add_camera,
    add_cube,
    add_plane,
    add_sphere,
    empty_scene,
    node_material,
)
from devkit.render_io import render_combined


def _emitter(name, color):
    """A surface of one colour whatever the light: an Emission shader."""
    material = node_material(name)
    tree = material.node_tree
    emission = tree.nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (*color, 1.0)
    tree.links.new(emission.outputs[0], tree.nodes["Material Output"].inputs["Surface"])
    return material


def _flat_scene():
    scene = empty_scene(96, 64)
    add_plane(size=30.0, material=_emitter("Floor", (0.2, 0.2, 0.2)))
    add_sphere(location=(-0.9, 0.5, 1.0), material=_emitter("Red", (0.9, 0.1, 0.1)), smooth=True)
    add_cube(
        size=1.2,
        location=(1.2, -0.2, 0.6),
        rotation=(0.0, 0.0, 0.5),
        material=_emitter("Blue", (0.1, 0.2, 0.9)),
    )
    add_cube(
        size=0.05,
        location=(0.3, -1.0, 0.8),
        scale=(1.0, 1.0, 12.0),
        material=_emitter("Thin", (0.9, 0.9, 0.1)),
    )  # thinner than a pixel
    add_camera(location=(0.0, -7.0, 3.5), rotation=(math.radians(68), 0.0, 0.0), lens=35.0)
    return scene


def _render(scene, tmp_path, name, shading, samples, monkeypatch):
    stats = tmp_path / f"{name}.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats))
    scene.lucent.aa_samples, scene.lucent.aa_shading = samples, shading
    image = render_combined(scene, tmp_path, name)
    return image, json.loads(stats.read_text().splitlines()[-1])


def test_flat_colours_once_a_pixel_are_every_sample_s(tmp_path, monkeypatch):
    """One colour per surface: every sample's colour is its surface's, found at a centre
    nearby; only a surface thinner than the pixels, which no centre saw, may take its
    pixel's own."""
    scene = _flat_scene()
    once, stats = _render(scene, tmp_path, "once", "PIXEL", 8, monkeypatch)
    every, every_stats = _render(scene, tmp_path, "every", "SAMPLE", 8, monkeypatch)
    names = [p["name"].split("[")[0] for p in stats["passes"]]
    assert names.count("surface") == 1 and names.count("decoupled") == 8
    assert "decoupled" not in [p["name"].split("[")[0] for p in every_stats["passes"]]
    error = np.abs(once - every).max(axis=-1)
    thin = (np.abs(every[..., 0] - every[..., 2]) < 0.3) & (every[..., 0] > 0.25)  # yellow
    near_thin = np.zeros_like(thin)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            near_thin |= np.roll(np.roll(thin, dy, 0), dx, 1)
    print(f"flat colours: {int((error > 1e-5).sum())} pixels differ, worst {error.max():.3f}")
    assert (error[~near_thin] < 1e-5).all()
    assert np.abs(once - every)[near_thin].mean() < 0.2


def test_shaded_once_a_pixel_against_many_samples(tmp_path, monkeypatch):
    """Lit, shadowed surfaces: at 8 samples the decoupled frame's error against a 64-sample
    frame is within a small factor of the per-sample frame's (what it loses: the shading's
    variation inside a pixel), far below one sample's."""
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    scene.render.resolution_x, scene.render.resolution_y = 160, 90
    reference, _ = _render(scene, tmp_path, "reference", "SAMPLE", 64, monkeypatch)

    def error(image):
        return np.abs(image[..., :3] - reference[..., :3]).mean() / reference[..., :3].mean()

    once = error(_render(scene, tmp_path, "once", "PIXEL", 8, monkeypatch)[0])
    every = error(_render(scene, tmp_path, "every", "SAMPLE", 8, monkeypatch)[0])
    single = error(_render(scene, tmp_path, "single", "SAMPLE", 1, monkeypatch)[0])
    print(
        f"against 64 samples: once a pixel {100 * once:.3f} %, every sample "
        f"{100 * every:.3f} %, one sample {100 * single:.3f} %"
    )
    assert once < 3.0 * every and once < 0.6 * single


def test_a_lens_shades_every_sample(tmp_path, monkeypatch):
    """Through a lens each sample sees from another point: no centre's shading is its."""
    scene = _flat_scene()
    camera = scene.camera.data
    camera.dof.use_dof, camera.dof.focus_distance, camera.dof.aperture_fstop = True, 7.0, 1.0
    scene.lucent.dof_method = "ACCUMULATE"
    _image, stats = _render(scene, tmp_path, "lens", "PIXEL", 4, monkeypatch)
    names = [p["name"].split("[")[0] for p in stats["passes"]]
    assert names.count("surface") == 4 and "decoupled" not in names
