"""Final-render output: Combined, Depth, alpha, resolution, anti-aliasing, stats."""

import json
import math

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_cube, add_light, add_plane, diffuse_material
from devkit.render_io import render_passes
from lucent.core.aa_pattern import blackman_harris, sample_offsets

SUN = 3.0
ALBEDO = 0.8
LAMBERT_SUN = ALBEDO * SUN / math.pi  # outgoing radiance of a Lambert plane facing the sun


def lit_plane(scene, size=4.0):
    add_plane(size=size, material=diffuse_material(color=(ALBEDO,) * 3))
    add_light("SUN", energy=SUN)


def test_combined_is_scene_linear_lambert(scene, tmp_path):
    lit_plane(scene)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    combined = render_passes(scene, tmp_path)["Combined"]
    assert combined.shape == (64, 64, 4)
    np.testing.assert_allclose(combined[..., :3], LAMBERT_SUN, rtol=1e-5)
    np.testing.assert_array_equal(combined[..., 3], 1.0)


def test_depth_pass_is_camera_plane_distance(scene, tmp_path):
    """Z is the distance along the camera axis (as Cycles writes it), 1e10 on background."""
    add_plane(size=2.0, material=diffuse_material())
    add_light("SUN")
    add_camera(location=(0, 0, 4), lens=50.0)
    bpy.context.view_layer.use_pass_z = True
    scene.render.film_transparent = True
    passes = render_passes(scene, tmp_path)
    depth = passes["Depth"]
    assert depth.shape == (64, 64)
    # The plane at z=0 seen straight down from z=4: every covered pixel has depth 4 exactly,
    # including off-axis ones, whose Euclidean distance is larger.
    covered = passes["Combined"][..., 3] == 1.0
    assert covered[32, 32] and not covered[0, 0]
    np.testing.assert_allclose(depth[covered], 4.0, rtol=1e-5)
    np.testing.assert_array_equal(depth[passes["Combined"][..., 3] == 0.0], 1.0e10)


def test_film_transparent_gives_alpha(scene, tmp_path):
    add_cube(size=1.0, material=diffuse_material())
    add_light("SUN")
    from devkit.builders import set_world_color

    set_world_color(scene, (0.2, 0.3, 0.4))
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    opaque = render_passes(scene, tmp_path, "opaque")["Combined"]
    np.testing.assert_allclose(opaque[0, 0], (0.2, 0.3, 0.4, 1.0), rtol=1e-6)
    scene.render.film_transparent = True
    clear = render_passes(scene, tmp_path, "clear")["Combined"]
    np.testing.assert_array_equal(clear[0, 0], 0.0)  # premultiplied: no world colour
    assert clear[32, 32, 3] == 1.0
    np.testing.assert_allclose(clear[32, 32], opaque[32, 32], rtol=1e-6)


def test_resolution_percentage(scene, tmp_path):
    lit_plane(scene)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    scene.render.resolution_x, scene.render.resolution_y = 120, 80
    scene.render.resolution_percentage = 50
    combined = render_passes(scene, tmp_path)["Combined"]
    assert combined.shape == (40, 60, 4)
    np.testing.assert_allclose(combined[..., 0], LAMBERT_SUN, rtol=1e-5)


def _edge_scene(scene, edge_px):
    """A plane whose right edge is a vertical line `edge_px` pixels right of pixel column 31's
    centre, filling everything to its left; ortho camera, 1 px = 1/32 m."""
    scene.render.film_transparent = True
    size = 4.0
    plane = add_plane(size=size, material=diffuse_material())
    plane.location.x = -size / 2 + (edge_px - 0.5) / 32.0
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    add_light("SUN")


def _filter_cdf(x, width):
    xs = np.linspace(-width, width, 20001)  # Blender's filter_size is the window's radius
    w = blackman_harris(xs, width)
    return float(np.trapz(w[xs <= x], xs[xs <= x]) / np.trapz(w, xs))


@pytest.mark.parametrize("filter_size", [1.5, 2.5])
def test_antialiasing_follows_the_pixel_filter(scene, tmp_path, filter_size):
    """An edge's coverage: exactly the fraction of this pattern's samples left of the edge,
    and with many samples Blender's Blackman-Harris filter integrated up to the edge."""
    edge = 0.3
    _edge_scene(scene, edge)
    scene.render.filter_size = filter_size
    scene.lucent.aa_samples = 8
    alpha8 = render_passes(scene, tmp_path, "aa8")["Combined"][..., 3]
    offsets = sample_offsets(8, filter_size)[:, 0]
    # Column 31's centre is `edge` px left of the edge; column 32's is 1 - edge right of it.
    for column, distance in ((31, edge), (32, edge - 1.0), (30, edge + 1.0)):
        expected = np.mean(offsets < distance)
        np.testing.assert_allclose(alpha8[10:54, column], expected, atol=1e-6)
    scene.lucent.aa_samples = 256
    alpha = render_passes(scene, tmp_path, "aa256")["Combined"][..., 3]
    for column, distance in ((31, edge), (32, edge - 1.0)):
        np.testing.assert_allclose(
            alpha[10:54, column], _filter_cdf(distance, filter_size), atol=0.01
        )
    assert alpha[32, 20] == 1.0 and alpha[32, 45] == 0.0


def test_one_sample_is_plain_rasterisation(scene, tmp_path):
    _edge_scene(scene, 0.3)
    scene.lucent.aa_samples = 1
    alpha = render_passes(scene, tmp_path)["Combined"][..., 3]
    assert set(np.unique(alpha)) == {0.0, 1.0}
    assert alpha[32, 31] == 1.0 and alpha[32, 32] == 0.0


def test_stats_lines(scene, tmp_path, monkeypatch):
    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    lit_plane(scene, size=1.0)
    behind = add_cube(size=0.5, material=diffuse_material("Other"), name="Behind")
    behind.location = (0, 0, 20)  # behind the camera: culled
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    scene.lucent.aa_samples = 4
    from lucent.final_render import free_final_renderer

    free_final_renderer()  # start cold: shaders compile in the first frame only
    render_passes(scene, tmp_path, "a")
    scene.frame_set(3)
    render_passes(scene, tmp_path, "b")
    first, second = (json.loads(line) for line in stats_file.read_text().splitlines())
    assert first["frame"] == 1 and second["frame"] == 3
    assert (first["width"], first["height"], first["samples"]) == (64, 64, 4)
    names = [p["name"] for p in first["passes"]]
    assert names[0] == "snapshot" and names[-2:] == ["readback", "write_result"]
    assert names.count("accumulate[0]") == 1 and "surface[3]" in names
    assert all(p["ms"] >= 0 for p in first["passes"])
    assert first["triangles"] == 2 * 4  # the plane's 2 triangles in each of 4 samples
    # One surface draw per sample, one accumulate pass, and the sun's shadow map draws both
    # casters (the cube behind the camera still shades the plane below it); the second frame
    # reuses the map.
    assert first["draw_calls"] == 4 + 1 + 2 and second["draw_calls"] == 4 + 1
    assert [s["name"] for s in second["skipped"]] == ["shadow[0]"]
    assert first["objects_culled"] == 1
    assert first["shader_variants_compiled"] >= 2 and second["shader_variants_compiled"] == 0
    assert first["total_ms"] >= sum(p["ms"] for p in first["passes"]) * 0.99


def test_empty_scene_plan_skips_geometry(scene, tmp_path, monkeypatch):
    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    from devkit.builders import set_world_color

    set_world_color(scene, (0.1, 0.2, 0.3))
    add_camera()
    combined = render_passes(scene, tmp_path)["Combined"]
    np.testing.assert_allclose(
        combined, np.broadcast_to((0.1, 0.2, 0.3, 1.0), (64, 64, 4)), rtol=1e-6
    )
    stats = json.loads(stats_file.read_text().splitlines()[-1])
    gpu_passes = [p["name"] for p in stats["passes"]][1:-2]
    assert gpu_passes == ["background[0]"] and stats["samples"] == 1


def test_progress_and_cancellation_between_samples(scene, tmp_path, monkeypatch):
    """The renderer reports progress after each sample and asks for a break before each; the
    engine's own update_progress/test_break are wrapped to watch and to press Esc."""
    from lucent.core.renderer import Renderer

    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    lit_plane(scene)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    scene.lucent.aa_samples = 8
    progress, checks, cancel_after = [], [], [None]
    original = Renderer.render

    def watched(self, snapshot, camera, settings, *, progress=None, should_stop=None, **kw):
        def on_progress(value):
            progress_log.append(value)
            progress(value)  # the engine's update_progress still runs

        def on_break():
            checks.append(len(progress_log))
            return should_stop() or (
                cancel_after[0] is not None and len(progress_log) >= cancel_after[0]
            )

        return original(
            self, snapshot, camera, settings, progress=on_progress, should_stop=on_break, **kw
        )

    progress_log = progress
    monkeypatch.setattr(Renderer, "render", watched)
    render_passes(scene, tmp_path, "full")
    assert progress == [pytest.approx((i + 1) / 8) for i in range(8)]
    assert checks == list(range(8))
    assert stats_file.read_text().count("\n") == 1

    progress.clear()
    checks.clear()
    cancel_after[0] = 3  # the user presses Esc during the third sample
    bpy.ops.render.render()
    assert len(progress) == 3 and checks == [0, 1, 2, 3]  # no fourth sample was drawn
    assert stats_file.read_text().count("\n") == 1  # a cancelled frame writes no stats
