"""Motion blur from Blender's Motion Blur settings (issue 11, point 3; core/motion_blur.py,
final_render.py): the frame's samples spread over the shutter, the scene evaluated at each
step's time. devkit/motion_scene.py against Cycles' motion blur; the Position moves the blur
by the distance the object covers in the shutter; a frame is the same whatever was rendered
before it, and the user's scene is left at its frame."""

import bpy
import numpy as np
import pytest

from devkit.comparison_scene import setup_cycles
from devkit.motion_scene import SPEED, build
from devkit.render_io import render_passes

LUMA = np.array([0.2126, 0.7152, 0.0722])


def _lucent(folder, name, samples=32, **kw):
    scene = build("LUCENT", **kw)
    scene.lucent.aa_samples = samples
    scene.render.filter_size = 0.0
    return scene, render_passes(scene, folder, name)["Combined"]


@pytest.mark.slow
def test_motion_blur_matches_cycles(tmp_path):
    """Mean |dY| / mean Y against Cycles' motion blur (256 spp): measured 0.19 % with 16 steps
    of 2 samples; without motion blur 3.51 %."""
    cycles = render_passes(setup_cycles(build("CYCLES"), 256), tmp_path, "cycles")["Combined"]
    reference = cycles[..., :3] @ LUMA
    errors = {}
    for blur in (True, False):
        _scene, image = _lucent(tmp_path, f"blur {blur}", use_motion_blur=blur)
        errors[blur] = float(np.abs(image[..., :3] @ LUMA - reference).mean() / reference.mean())
    print(f"motion blur {100 * errors[True]:.2f} %, none {100 * errors[False]:.2f} %")
    assert errors[True] < 0.01 and errors[True] < 0.25 * errors[False]


def test_the_position_moves_the_blur_by_the_shutters_travel(tmp_path):
    """Start (the shutter opens on the frame) against End (it closes on it): the moving
    sphere's light moves by its speed times the shutter, 0.6 m, 17.8 px at its 6 m (measured
    18.1 px: the sun lights the side the camera sees a little differently either side)."""
    scene, still = _lucent(tmp_path, "still", samples=16)
    centroids = {}
    for position in ("START", "END"):
        _scene, image = _lucent(tmp_path, position, samples=16, position=position)
        weight = np.abs(image[..., :3] - _background(tmp_path)[..., :3]).sum(axis=2)
        x = np.arange(image.shape[1]) + 0.5
        centroids[position] = float((weight.sum(axis=0) * x).sum() / weight.sum())
    focal_px = 0.5 * 128 * (2 * 50 / 36)
    expected = SPEED * 0.5 * focal_px / 6.0
    shift = centroids["START"] - centroids["END"]
    print(f"blur moved {shift:.2f} px, expected {expected:.2f} px")
    assert abs(shift - expected) < 0.05 * expected
    assert np.abs(still).sum() > 0


def _background(folder):
    """The scene without the moving sphere (its blur is what differs from it)."""
    scene = build("LUCENT")
    scene.lucent.aa_samples = 1
    scene.render.filter_size = 0.0
    next(o for o in scene.objects if o.name.startswith("Sphere")).hide_render = True
    return render_passes(scene, folder, "background")["Combined"]


def test_a_frame_is_the_same_whatever_came_before(tmp_path):
    """Frame 2 rendered alone, and after frame 3, bit for bit (a farm's split range); the
    scene is left at its frame, the sphere where frame 2 puts it."""
    scene, alone = _lucent(tmp_path, "alone", samples=8)
    scene.frame_set(3)
    render_passes(scene, tmp_path, "three")
    scene.frame_set(2)
    again = render_passes(scene, tmp_path, "again")["Combined"]
    np.testing.assert_array_equal(alone, again)
    assert scene.frame_current == 2 and scene.frame_subframe == 0.0
    sphere = next(o for o in scene.objects if o.name.startswith("Sphere"))
    assert abs(sphere.location.x) < 1e-6


def test_the_motion_blur_panel_draws_what_lucent_reads():
    from types import SimpleNamespace

    import lucent.ui as ui
    from devkit.panels import PanelRecorder

    scene = build("LUCENT", size=(8, 8))
    body = []
    ui.LUCENT_PT_motion_blur.draw(
        SimpleNamespace(layout=PanelRecorder(body)), SimpleNamespace(scene=scene)
    )
    assert body[:4] == [
        "motion_blur_position",
        "motion_blur_shutter",
        "motion_blur_method",
        "motion_blur_steps",
    ]
    assert body[4:] == ["label:Final renders only: the viewport draws the frame's instant"]
    scene.lucent.motion_blur_method = "RECONSTRUCT"  # what the reconstruction reads instead
    body.clear()
    ui.LUCENT_PT_motion_blur.draw(
        SimpleNamespace(layout=PanelRecorder(body)), SimpleNamespace(scene=scene)
    )
    assert body[2:] == [
        "motion_blur_method",
        "motion_samples",
        "motion_max_blur",
        "label:Object and camera motion; the viewport in playback",
    ]
    assert "LUCENT" in ui.LUCENT_PT_motion_blur.COMPAT_ENGINES
    assert bpy.context.scene.render.use_motion_blur


def test_the_stats_show_the_steps_and_nothing_without(tmp_path, monkeypatch):
    """Motion blur's steps in the stats (every step's passes, the frame's samples); without it
    one step and the passes of one render (disabled effects add no pass)."""
    import json

    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    _lucent(tmp_path, "blurred", samples=8)
    _lucent(tmp_path, "sharp", samples=8, use_motion_blur=False)
    blurred, sharp = (json.loads(line) for line in stats_file.read_text().splitlines())
    assert (blurred["motion_steps"], blurred["samples"]) == (8, 8)
    assert (sharp["motion_steps"], sharp["samples"]) == (1, 8)
    assert not blurred["depth_of_field"] and not sharp["depth_of_field"]
    surfaces = [sum(p["name"].startswith("surface") for p in s["passes"]) for s in (blurred, sharp)]
    assert surfaces == [8, 8]  # a surface pass a sample either way
    assert sum(p["name"] == "snapshot" for p in sharp["passes"]) == 1
