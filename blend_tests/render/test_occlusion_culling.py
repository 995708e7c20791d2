"""Occlusion culling (issue 12 point 4; lucent/core/occlusion_culling.py): a culled frame is
the unculled frame bit for bit, the stats say what it left out, and it leaves out nothing a
sample sees through a gap."""

import json

import numpy as np
import pytest

from devkit.builders import (
    add_camera,
    add_cube,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
)
from devkit.render_io import render_combined


def _scene(gap=0.0, samples=4):
    """A wall near the camera hiding a grid of 60 cubes, 8 cubes in front of it; `gap`: a slit
    of that width (m) down the wall's middle."""
    scene = empty_scene(96, 64)
    wall_material, box_material = diffuse_material("Wall"), diffuse_material("Box", (0.2, 0.5, 0.8))
    if gap:
        for side in (-1, 1):
            add_cube(
                size=1.0,
                location=(side * (2.0 + gap / 2), 0.0, 1.5),
                scale=(4.0, 0.2, 3.0),
                material=wall_material,
            )
    else:
        add_cube(size=1.0, location=(0.0, 0.0, 1.5), scale=(8.0, 0.2, 3.0), material=wall_material)
    for i in range(60):
        add_cube(
            size=0.4,
            location=(-3.0 + (i % 10) * 0.66, 2.0 + (i // 10) * 0.8, 0.6),
            material=box_material,
        )
    for i in range(8):
        add_cube(size=0.3, location=(-2.0 + i * 0.6, -1.5, 0.3), material=box_material)
    add_plane(size=30.0, material=diffuse_material("Floor"))
    add_light("SUN", energy=2.0, rotation=(0.6, 0.2, 0.3))
    add_camera(location=(0.0, -8.0, 1.2), rotation=(np.radians(88), 0.0, 0.0), lens=35.0)
    scene.lucent.aa_samples = samples
    return scene


def _render(scene, tmp_path, name, culling, monkeypatch):
    stats = tmp_path / f"{name}.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats))
    scene.lucent.use_occlusion_culling = culling
    image = render_combined(scene, tmp_path, name)
    return image, json.loads(stats.read_text().splitlines()[-1])


@pytest.mark.parametrize("gap", [0.0, 0.05])
def test_a_culled_frame_is_the_unculled_frame(tmp_path, monkeypatch, gap):
    """Without a gap the wall hides the 60 cubes; a 5 cm slit (under a pixel wide at 8 m:
    some samples see through it, others not) keeps what any sample sees through it."""
    scene = _scene(gap)
    culled, stats = _render(scene, tmp_path, "culled", True, monkeypatch)
    whole, whole_stats = _render(scene, tmp_path, "whole", False, monkeypatch)
    occlusion = stats["occlusion"]
    print(gap, occlusion, stats["draw_calls"], whole_stats["draw_calls"])
    assert whole_stats["occlusion"] is None
    assert occlusion["occluders"] >= 1 and occlusion["tested"] == len(scene.objects) - 2
    if not gap:
        assert occlusion["culled"] >= 55  # of the 60 behind the wall
    assert occlusion["culled"] < 60 + 1
    np.testing.assert_array_equal(culled, whole)


def test_occlusion_culling_leaves_the_frame_when_too_few_draws(tmp_path, monkeypatch):
    scene = empty_scene(32, 32)
    add_cube(size=1.0, material=diffuse_material("A"))
    add_camera(location=(0.0, -5.0, 0.0), rotation=(np.radians(90), 0.0, 0.0))
    _image, stats = _render(scene, tmp_path, "few", True, monkeypatch)
    assert stats["occlusion"] is None and not any(
        p["name"].startswith("hiz") for p in stats["passes"]
    )


def test_an_instanced_draw_keeps_only_its_instances_in_sight(tmp_path, monkeypatch):
    """Collection instances of one cube drawn together: those behind the wall are left out of
    the instanced draw, those in front kept; the same picture."""
    from devkit.builders import add_collection_instances

    scene = empty_scene(96, 64)
    add_cube(
        size=1.0, location=(0.0, 0.0, 1.5), scale=(8.0, 0.2, 3.0), material=diffuse_material("W")
    )
    cube = add_cube(size=0.4, material=diffuse_material("Box", (0.2, 0.5, 0.8)))
    behind = [
        ((-3.0 + (i % 10) * 0.66, 2.0 + (i // 10) * 0.8, 0.6), (0, 0, 0), (1, 1, 1))
        for i in range(40)
    ]
    front = [((-2.0 + i * 0.6, -1.5, 0.3), (0, 0, 0), (1, 1, 1)) for i in range(8)]
    add_collection_instances(cube, behind + front)
    for i in range(16):  # enough draws for culling to be planned
        add_cube(size=0.2, location=(-3.0 + i * 0.4, 3.0, 0.2), material=diffuse_material("S"))
    add_plane(size=30.0, material=diffuse_material("Floor"))
    add_light("SUN", energy=2.0, rotation=(0.6, 0.2, 0.3))
    add_camera(location=(0.0, -8.0, 1.2), rotation=(np.radians(88), 0.0, 0.0), lens=35.0)
    scene.lucent.aa_samples = 2
    culled, stats = _render(scene, tmp_path, "culled", True, monkeypatch)
    whole, _stats = _render(scene, tmp_path, "whole", False, monkeypatch)
    occlusion = stats["occlusion"]
    print(occlusion)
    assert occlusion["instances_culled"] >= 40 + 16 - 4
    np.testing.assert_array_equal(culled, whole)
