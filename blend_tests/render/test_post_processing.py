"""Post-processing through the engine (issue 11, points 1, 4, 6; core/post/): the settings of
Render > Bloom, Auto Exposure and Color Grade reach the Combined pass as their twins compute
from the frame without them; a frame drawn in motion steps post-processes their sum once;
disabled effects plan no pass (the viewport: test_viewport_path.py)."""

import json

import numpy as np
import pytest

from devkit.post_scene import build
from devkit.render_io import render_passes
from lucent.core.post.post_options import BloomOptions, ExposureOptions
from lucent.reference import bloom as twin
from lucent.reference import exposure as exposure_twin

LUMA = np.array([0.2126, 0.7152, 0.0722])


def _render(folder, name, samples=4, **settings):
    scene = build()
    scene.lucent.aa_samples = samples
    for key, value in settings.items():
        setattr(scene.lucent, key, value)
    # Rows bottom-up, as the GPU and the twins hold them.
    return scene, render_passes(scene, folder, name)["Combined"][::-1].astype(np.float64)


def _bloom_twin(color, options):
    h, w = color.shape[:2]
    levels = twin.chain_length(w, h, options.size)
    canvas, offset = twin.dual_canvas(w, h, levels)
    highlight = twin.on_canvas(
        twin.highlights(color, options.threshold, options.knee, options.maximum), canvas, offset
    )
    bloom = twin.dual_bloom(highlight, levels, karis=not options.scatter)
    return twin.composite_dual(
        color, bloom, highlight, options.strength, options.tint, options.scatter, offset
    )


def test_bloom_in_the_combined_pass_is_its_twins(tmp_path):
    """Dual filter, Add, threshold 2: the render with bloom equals the twin's bloom of the
    render without (1e-4 of the peak); the glow reaches past the spheres (the dark floor a
    few pixels beside the bright sphere brightens by more than 10 %)."""
    _scene, plain = _render(tmp_path, "plain")
    settings = dict(
        bloom=True, bloom_threshold=2.0, bloom_strength=0.5, bloom_blend="ADD", bloom_size=0.3
    )
    _scene, bloomed = _render(tmp_path, "bloom", **settings)
    options = BloomOptions(threshold=2.0, strength=0.5, size=0.3, scatter=False)
    reference = _bloom_twin(plain, options)
    error = np.abs(bloomed - reference).max() / np.abs(reference).max()
    print(f"bloom against its twin: {error:.2e} of the peak")
    assert error < 1e-4
    y_plain, y_bloom = plain[..., :3] @ LUMA, bloomed[..., :3] @ LUMA
    beside = (y_plain < 0.5) & (y_bloom > 1.1 * y_plain)
    assert beside.sum() > 50


def test_scatter_keeps_the_frames_light_and_the_thesis_chain_adds(tmp_path):
    """Scatter (the default blend): the light moves and the frame's total stays, but for what
    reaches the frame's edge and leaves it: within 0.5 % at Size 0.15 (measured 0.2 %; at the
    default 0.5, 1.4 % of this 128 x 72 frame's light leaves); the thesis chain equals its
    twin."""
    _scene, plain = _render(tmp_path, "plain")
    _scene, scattered = _render(
        tmp_path, "scatter", bloom=True, bloom_strength=1.0, bloom_size=0.15
    )
    total = scattered[..., :3].sum() / plain[..., :3].sum()
    print(f"scatter: the frame's light x {total:.4f}")
    assert abs(total - 1.0) < 0.005
    assert np.abs(scattered - plain).max() > 1.0  # it did move light
    _scene, thesis = _render(
        tmp_path, "thesis", bloom=True, bloom_method="THESIS", bloom_threshold=1.0
    )
    reference = twin.composite_thesis(plain, twin.thesis_blur(plain), 1.0, 0.1, (1, 1, 1))
    assert np.abs(thesis - reference).max() / np.abs(reference).max() < 1e-4


def test_auto_exposure_and_grades_in_the_combined_pass(tmp_path, monkeypatch):
    """The metered exposure is the frame's own (its twin from the frame without it, 1e-4 EV)
    and in the stats; the Combined pass is the frame times 2^EV, then greyscale."""
    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    _scene, plain = _render(tmp_path, "plain")
    _scene, exposed = _render(
        tmp_path,
        "exposed",
        auto_exposure=True,
        exposure_low_percent=5.0,
        exposure_high_percent=95.0,
        color_grade="GREYSCALE",
    )
    stats = [json.loads(line) for line in stats_file.read_text().splitlines()]
    assert stats[0]["exposure_ev"] is None
    options = ExposureOptions(low_percent=5.0, high_percent=95.0)
    sums, counts = exposure_twin.block_log_luminance(plain)
    ev = exposure_twin.metered_ev(sums, counts, options)
    print(
        f"metered {stats[1]['exposure_ev']:.4f} EV, twin {ev:.4f}, pixels "
        f"{exposure_twin.pixel_ev(plain, options):.4f}"
    )
    assert abs(stats[1]["exposure_ev"] - ev) < 1e-4
    reference = exposure_twin.grade(plain * np.array([2.0**ev] * 3 + [1.0]), "GREYSCALE")
    assert np.abs(exposed - reference).max() / np.abs(reference).max() < 1e-4
    assert np.allclose(exposed[..., 0], exposed[..., 2])


def test_disabled_effects_plan_no_pass(tmp_path, monkeypatch):
    """Every effect off: no post pass in the stats; each on: its passes and the composite."""
    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    _render(tmp_path, "off")
    _render(tmp_path, "bloom", bloom=True)
    _render(tmp_path, "sepia", color_grade="SEPIA")
    off, bloom, sepia = (
        [p["name"] for p in json.loads(line)["passes"]]
        for line in stats_file.read_text().splitlines()
    )
    post = ("bloom", "exposure", "post_composite")
    assert not [n for n in off if n.startswith(post)]
    assert bloom.count("post_composite") == 1 and "bloom_highlights" in bloom
    assert [n for n in sepia if n.startswith(post)] == ["post_composite"]


def test_motion_steps_are_post_processed_once(tmp_path, monkeypatch):
    """With motion blur the bloom runs once, over the steps' sum, after the last step."""
    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    scene = build(moving=True)
    scene.render.use_motion_blur = True
    scene.lucent.aa_samples = 4
    scene.lucent.bloom = True
    image = render_passes(scene, tmp_path, "moving")["Combined"]
    stats = json.loads(stats_file.read_text().splitlines()[-1])
    names = [p["name"] for p in stats["passes"]]
    assert stats["motion_steps"] == 4
    assert names.count("bloom_highlights") == 1 and names.count("post_composite") == 1
    last_surface = max(i for i, n in enumerate(names) if n.startswith("surface"))
    assert names.index("bloom_highlights") > last_surface
    assert np.isfinite(image).all()


def test_the_panels_show_what_each_method_reads():
    """Render > Bloom draws the settings its method reads and no other: a drawn setting
    changes the options, a setting it hides does not (post_options.BLOOM_METHOD_OPTIONS)."""
    from types import SimpleNamespace

    import lucent.ui_post as ui_post
    from devkit.panels import PanelRecorder
    from lucent.core.post.post_options import BLOOM_PROPERTIES, read_bloom

    scene = build(size=(8, 8))
    props = scene.lucent
    props.bloom = True
    changed = {
        "bloom_threshold": 3.0,
        "bloom_knee": 0.1,
        "bloom_clamp": 5.0,
        "bloom_strength": 0.7,
        "bloom_size": 0.9,
        "bloom_tint": (0.2, 0.3, 0.4),
        "bloom_blend": "ADD",
        "bloom_kernel": "FULL_2D",
    }
    assert set(changed) == {name for name, _convert in BLOOM_PROPERTIES.values()}
    for method in ("DUAL", "THESIS"):
        props.bloom_method = method
        body = []
        ui_post.LUCENT_PT_bloom.draw(
            SimpleNamespace(layout=PanelRecorder(body)), SimpleNamespace(scene=scene)
        )
        assert body[0] == "bloom_method"
        for name, value in changed.items():
            before = read_bloom(props)
            old = getattr(props, name)
            old = tuple(old) if name == "bloom_tint" else old
            setattr(props, name, value)
            assert (read_bloom(props) != before) == (name in body), (method, name)
            setattr(props, name, old)
    for panel in ui_post.CLASSES:
        assert "LUCENT" in panel.COMPAT_ENGINES


def test_the_viewport_trail_mixes_in_the_previous_redraw():
    """Thesis 7.3.1 in the viewport: a redraw is alpha times the last result plus (1 - alpha)
    times its own frame, alpha = exp(-1 / (fps time)); the first redraw is its own frame; final
    renders have no trail."""
    import math

    import bpy

    from devkit.gpu_probe import run_on_gpu
    from lucent.snapshot.builder import render_settings
    from lucent.viewport import ViewportSession

    scene = build(size=(64, 36))
    scene.lucent.motion_trail, scene.lucent.motion_trail_time = True, 0.1
    scene.lucent.viewport_aa_samples = 1
    scene.render.fps, scene.render.fps_base = 24, 1.0
    alpha = math.exp(-1.0 / 2.4)
    view_layer = bpy.context.view_layer
    assert render_settings(scene, view_layer, viewport=True).trail_alpha == pytest.approx(alpha)
    assert render_settings(scene, view_layer).trail_alpha == 0.0
    sessions = [ViewportSession(), ViewportSession()]

    def draw(session):
        return run_on_gpu(lambda: _viewport_draw(session, scene)).read_color()

    try:
        first = draw(sessions[0])
        bright = next(o for o in scene.objects if o.active_material.name == "Bright")
        bright.location.x += 0.8
        view_layer.update()
        second = draw(sessions[0])
        alone = draw(sessions[1])  # the moved scene's first redraw
    finally:
        run_on_gpu(lambda: [s.free() for s in sessions])
    assert np.abs(alone - first).max() > 1.0  # it did move
    np.testing.assert_allclose(second, alpha * first + (1 - alpha) * alone, atol=1e-4)


def _viewport_draw(session, scene, size=(64, 36)):
    """One redraw of `session` through the scene's camera (inside the GPU context)."""
    from types import SimpleNamespace

    import bpy

    depsgraph = bpy.context.evaluated_depsgraph_get()
    camera = scene.camera.evaluated_get(depsgraph)
    region = SimpleNamespace(width=size[0], height=size[1])
    region_data = SimpleNamespace(
        view_matrix=camera.matrix_world.normalized().inverted(),
        window_matrix=camera.calc_matrix_camera(depsgraph, x=size[0], y=size[1]),
    )
    session.update(depsgraph)
    return session.render_view(depsgraph, region, region_data)


def test_the_viewport_exposure_adapts_in_playback():
    """Frame 1, then the sun 16 times brighter at frame 2: the viewport's exposure moves
    from frame 1's towards frame 2's own at Speed Up per second over 1/24 s; a redraw of the
    same frame (no playback step) takes frame 2's own exposure."""
    import math

    from devkit.gpu_probe import run_on_gpu
    from lucent.viewport import ViewportSession

    scene = build(size=(64, 36))
    scene.lucent.auto_exposure = True
    scene.lucent.exposure_low_percent, scene.lucent.exposure_high_percent = 0.0, 100.0
    scene.lucent.viewport_aa_samples = 1
    scene.render.fps, scene.render.fps_base = 24, 1.0
    sun = next(o for o in scene.objects if o.type == "LIGHT").data
    session, fresh = ViewportSession(), ViewportSession()

    def ev(s):
        return run_on_gpu(lambda: _viewport_draw(s, scene)).stats["exposure_ev"]

    try:
        scene.frame_set(1)
        first = ev(session)
        sun.energy *= 16.0
        scene.frame_set(2)
        adapted = ev(session)
        own = ev(fresh)
        again = ev(session)  # frame 2 redrawn: no step
    finally:
        run_on_gpu(lambda: (session.free(), fresh.free()))
    assert own < first - 1.0  # brighter: less exposure
    rate = scene.lucent.exposure_speed_up
    expected = first + (own - first) * (1 - math.exp(-rate / 24.0))
    assert adapted == pytest.approx(expected, abs=1e-4)
    assert again == pytest.approx(own, abs=1e-4)


def test_a_lut_grade_without_a_lut_strip_warns_and_grades_nothing(tmp_path, capfd):
    """Color Grade LUT with no image, then with a 64 x 64 image (not N^2 x N): the render goes
    on ungraded, saying why; the panel says it too."""
    import bpy

    from lucent.core.post.post_options import lut_message

    _scene, plain = _render(tmp_path, "plain")
    capfd.readouterr()
    scene, no_image = _render(tmp_path, "none", color_grade="LUT")
    captured = capfd.readouterr()
    assert "Color Grade LUT: choose a LUT image" in captured.out + captured.err
    image = bpy.data.images.new("Square", 64, 64)
    scene.lucent.color_grade_lut = image
    square = render_passes(scene, tmp_path, "square")["Combined"][::-1].astype(np.float64)
    captured = capfd.readouterr()
    assert "64 x 64 is not a LUT strip" in captured.out + captured.err
    assert (
        lut_message(image)
        == "Square: 64 x 64 is not a LUT strip (N^2 x N, e.g. 256 x 16 or 1024 x 32)"
    )
    np.testing.assert_array_equal(no_image, plain)
    np.testing.assert_array_equal(square, plain)
