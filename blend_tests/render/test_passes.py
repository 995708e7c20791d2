"""The data passes (issue 13, point 1; lucent/core/passes.py) against Cycles' own: Depth,
Mist, Normal, Position, Object Index and Material Index, registered under Blender's names and
written to the multilayer EXR. Cycles samples pixel centres here (a 0.01 px filter), as
Lucent's data pass does, so pixels compare one to one."""

import math

import numpy as np
import pytest

from devkit.builders import (
    add_camera,
    add_cube,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    empty_scene,
)
from devkit.comparison_scene import setup_cycles
from devkit.render_io import render_passes

PASSES = ("Depth", "Mist", "Normal", "Position", "Object Index", "Material Index")


def _scene(engine, falloff):
    scene = empty_scene(96, 64, engine=engine)
    floor = add_plane(size=30.0, material=diffuse_material("Floor"))
    sphere = add_sphere(location=(-0.9, 0.5, 1.0), material=diffuse_material("Red"), smooth=True)
    cube = add_cube(
        size=1.2,
        location=(1.2, -0.2, 0.6),
        rotation=(0.0, 0.0, 0.5),
        material=diffuse_material("B"),
    )
    floor.pass_index, sphere.pass_index, cube.pass_index = 1, 3, 7
    sphere.active_material.pass_index, cube.active_material.pass_index = 5, 2
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3))
    add_camera(location=(0.0, -7.0, 3.5), rotation=(math.radians(68), 0.0, 0.0), lens=35.0)
    layer = scene.view_layers[0]
    for flag in ("z", "mist", "normal", "position", "object_index", "material_index"):
        setattr(layer, f"use_pass_{flag}", True)
    mist = scene.world.mist_settings
    mist.start, mist.depth, mist.falloff = 3.0, 12.0, falloff
    scene.lucent.aa_samples = 1
    return scene


@pytest.mark.parametrize("falloff", ["QUADRATIC", "LINEAR", "INVERSE_QUADRATIC"])
def test_data_passes_match_cycles(tmp_path, falloff):
    lucent = render_passes(_scene("LUCENT", falloff), tmp_path, "lucent")
    cycles_scene = setup_cycles(_scene("CYCLES", falloff), samples=4)
    cycles = render_passes(cycles_scene, tmp_path, "cycles")
    for name in PASSES:
        assert name in lucent and lucent[name].shape == cycles[name].shape, name
    index = cycles["Object Index"]
    # Interior pixels: the same object over the 3 x 3 neighbourhood in Cycles' pass.
    padded = np.pad(index, 1, mode="edge")
    same = np.ones_like(index, dtype=bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            same &= (
                padded[1 + dy : 1 + dy + index.shape[0], 1 + dx : 1 + dx + index.shape[1]] == index
            )
    hit = np.linalg.norm(cycles["Normal"], axis=-1) > 0.5
    interior = same & hit
    assert interior.sum() > 0.5 * index.size and set(np.unique(index[interior])) == {1.0, 3.0, 7.0}

    cosine = np.sum(lucent["Normal"][interior] * cycles["Normal"][interior], axis=-1)
    angle = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    depth = np.abs(lucent["Depth"][interior] / cycles["Depth"][interior] - 1.0)
    position = np.linalg.norm(lucent["Position"][interior] - cycles["Position"][interior], axis=-1)
    mist = np.abs(lucent["Mist"] - cycles["Mist"])
    print(
        f"{falloff}: normal {angle.mean():.3f} deg mean, depth {100 * depth.mean():.4f} %, "
        f"position {position.mean():.2e} m, mist {mist[interior].mean():.5f} mean "
        f"{mist[interior].max():.5f} max"
    )
    assert angle.mean() < 1.0  # the target; measured 0.07 deg (facets against smooth)
    assert depth.mean() < 1e-3  # 0.1 %
    assert position.mean() < 1e-3 * 7.0
    assert mist[interior].max() < 0.01
    assert (mist[~hit] == 0.0).all() and (lucent["Mist"][~hit] == 1.0).all()
    np.testing.assert_array_equal(lucent["Object Index"][interior], index[interior])
    np.testing.assert_array_equal(
        lucent["Material Index"][interior], cycles["Material Index"][interior]
    )


def test_a_pass_nobody_asked_for_is_not_drawn(tmp_path, monkeypatch):
    """Without Normal, Position, an index or Mist there is no data pass in the frame."""
    import json

    monkeypatch.setenv("LUCENT_STATS", str(tmp_path / "stats.jsonl"))
    scene = _scene("LUCENT", "LINEAR")
    layer = scene.view_layers[0]
    passes = render_passes(scene, tmp_path, "all")
    drawn = json.loads((tmp_path / "stats.jsonl").read_text().splitlines()[-1])["passes"]
    assert "data_passes" in [p["name"] for p in drawn]
    for flag in ("mist", "normal", "position", "object_index", "material_index"):
        setattr(layer, f"use_pass_{flag}", False)
    plain = render_passes(scene, tmp_path, "plain")
    drawn = json.loads((tmp_path / "stats.jsonl").read_text().splitlines()[-1])["passes"]
    assert "data_passes" not in [p["name"] for p in drawn]
    assert set(plain) == {"Combined", "Depth"}
    np.testing.assert_array_equal(plain["Combined"], passes["Combined"])


def test_the_passes_panel_draws_what_lucent_writes():
    """Under Blender's Passes: the flags of the passes Lucent writes, nothing else; Blender's
    Mist Pass panel (start, depth, falloff) shown for Lucent as for EEVEE."""
    from types import SimpleNamespace

    import bpy

    import lucent.ui_passes as ui_passes
    from devkit.panels import PanelRecorder

    scene = empty_scene(8, 8)
    body = []
    context = SimpleNamespace(view_layer=scene.view_layers[0], scene=scene)
    ui_passes.LUCENT_PT_passes_data.draw(SimpleNamespace(layout=PanelRecorder(body)), context)
    assert body == [
        "use_pass_z",
        "use_pass_mist",
        "use_pass_normal",
        "use_pass_position",
        "use_pass_object_index",
        "use_pass_material_index",
    ]
    for name in ("VIEWLAYER_PT_layer_passes", "EEVEE_WORLD_PT_mist"):
        assert "LUCENT" in getattr(bpy.types, name).COMPAT_ENGINES
    assert "LUCENT" not in bpy.types.VIEWLAYER_PT_eevee_layer_passes_data.COMPAT_ENGINES
