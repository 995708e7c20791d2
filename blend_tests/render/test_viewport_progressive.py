"""The viewport's progressive samples (issue 12, point 6; lucent/viewport_progress.py): the
first redraw after a change draws a preview, each later one adds one AA sample, the finished
sum is the F12 frame of as many samples, and a finished view is not drawn again."""

from types import SimpleNamespace

import bpy
import numpy as np

from devkit.gpu_probe import run_on_gpu
from devkit.post_scene import build
from devkit.render_io import render_passes

SIZE = (64, 36)


def _view(scene, depsgraph, turn=0.0):
    """The region and region data of a view through the scene's camera, turned by `turn`
    radians about the view's vertical axis."""
    from mathutils import Matrix

    camera = scene.camera.evaluated_get(depsgraph)
    view = Matrix.Rotation(turn, 4, "Y") @ camera.matrix_world.normalized().inverted()
    region = SimpleNamespace(width=SIZE[0], height=SIZE[1])
    region_data = SimpleNamespace(
        view_matrix=view,
        window_matrix=camera.calc_matrix_camera(depsgraph, x=SIZE[0], y=SIZE[1]),
        view_perspective="CAMERA",
    )
    return region, region_data


def _redraws(session, scene, count, *, update=True, turn=0.0):
    """`count` redraws of `session` (the first after a depsgraph update when `update`):
    [(colour (top row first, as render_passes), stats, finished, frame)]."""

    def job():
        depsgraph = bpy.context.evaluated_depsgraph_get()
        if update:
            session.update(depsgraph)
        region, region_data = _view(scene, depsgraph, turn)
        drawn = []
        for _ in range(count):
            frame = session.render_view(depsgraph, region, region_data)
            drawn.append((frame.read_color()[::-1], frame.stats, frame.finished, frame))
        return drawn

    return run_on_gpu(job)


def _session():
    from lucent.viewport import ViewportSession

    return ViewportSession()


def test_the_viewport_adds_a_sample_a_redraw_up_to_the_f12_frame(tmp_path):
    """After a preview (one sample, hard shadows: shown, not summed), six redraws of one
    sample each, with bloom and a grade over their mean: the last is F12's six-sample frame."""
    scene = build(size=SIZE)
    scene.lucent.aa_samples = scene.lucent.viewport_aa_samples = 6
    scene.lucent.bloom = True
    scene.lucent.color_grade = "SEPIA"
    f12 = render_passes(scene, tmp_path, "f12")["Combined"]
    session = _session()
    try:
        drawn = _redraws(session, scene, 8)
    finally:
        run_on_gpu(session.free)
    assert [s["samples"] for _c, s, _f, _fr in drawn[:7]] == [1] * 7
    assert [s["progressive"]["samples"] for _c, s, _f, _fr in drawn[:7]] == list(range(7))
    assert [finished for _c, _s, finished, _fr in drawn] == [False] * 6 + [True, True]
    np.testing.assert_allclose(drawn[6][0], f12, rtol=1e-5, atol=1e-6)
    assert np.abs(drawn[0][0] - f12).max() > 0.05  # the preview: one sample's edges
    assert np.abs(drawn[1][0] - f12).max() > 0.05  # and the first summed sample's
    # A finished view is shown again, not drawn again.
    assert drawn[7][3] is drawn[6][3]


def test_an_edit_or_a_new_view_starts_the_samples_again(tmp_path):
    """After the samples finish, a moved object (a depsgraph update) and a turned view each
    restart with a preview, and that first redraw is a fresh session's first redraw."""
    scene = build(size=SIZE)
    scene.lucent.viewport_aa_samples = 4
    session, fresh = _session(), _session()
    bright = next(o for o in scene.objects if o.active_material.name == "Bright")
    try:
        before = _redraws(session, scene, 5)
        bright.location.x += 0.3
        bpy.context.view_layer.update()
        moved = _redraws(session, scene, 1)[0]
        alone = _redraws(fresh, scene, 1)[0]
        turned = _redraws(session, scene, 1, update=False, turn=0.05)[0]
    finally:
        run_on_gpu(lambda: (session.free(), fresh.free()))
    assert before[-1][2] and not moved[2] and not turned[2]
    assert moved[1]["progressive"] == {"samples": 0, "of": 4}  # the preview
    assert turned[1]["progressive"] == {"samples": 0, "of": 4}
    assert np.abs(moved[0] - before[-1][0]).max() > 0.5  # it did move
    np.testing.assert_array_equal(moved[0], alone[0])
    assert np.abs(turned[0] - moved[0]).max() > 0.05


def test_what_reads_the_redraw_before_draws_every_sample_each_redraw():
    """Auto exposure adapts from redraw to redraw (viewport_motion.py), so its frame is drawn
    whole on each: every sample, finished at once."""
    scene = build(size=SIZE)
    scene.lucent.viewport_aa_samples = 3
    scene.lucent.auto_exposure = True
    session = _session()
    try:
        (_c, stats, finished, _f), again = _redraws(session, scene, 2)
    finally:
        run_on_gpu(session.free)
    assert finished and stats["samples"] == 3 and "progressive" not in stats
    assert again[1]["samples"] == 3  # drawn again: the exposure may still be adapting


def test_redraws_hold_the_same_gpu_memory():
    """Twenty edits of five redraws each (a preview, four samples): the session keeps the same sum textures and the
    same targets throughout (docs/BENCHMARKS.md measures the process's memory over 1000)."""
    scene = build(size=SIZE)
    scene.lucent.viewport_aa_samples = 4
    scene.lucent.bloom = True
    session = _session()
    bright = next(o for o in scene.objects if o.active_material.name == "Bright")

    def held():
        progress = session.progress
        return (
            id(progress._sum),
            id(progress._mean),
            sorted(session.renderer.targets.allocated().items()),
            sorted(session.renderer.post_targets.allocated().items()),
        )

    try:
        _redraws(session, scene, 5)
        first = run_on_gpu(held)
        for step in range(20):
            bright.location.x = 0.01 * step
            bpy.context.view_layer.update()
            _redraws(session, scene, 5)
        last = run_on_gpu(held)
    finally:
        run_on_gpu(session.free)
    assert first == last
