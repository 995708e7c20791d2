"""Big frames in tiles (issue 12, point 5; lucent/core/tiles.py): a frame drawn in tiles is
the frame drawn in one piece where both fit (shadow maps of every kind of light, sized
lights' glossy discs, hashed alpha, a lens's depth of field, GTAO, bloom, the Depth pass),
and a frame past the GPU's texture limit renders."""

import math

import bpy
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
    set_world_color,
)
from devkit.render_io import render_passes


def _veil(name="Veil", alpha=0.5):
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Alpha"].default_value = alpha
    bsdf.inputs["Roughness"].default_value = 0.2
    material.surface_render_method = "DITHERED"
    return material


def _glossy(name="Glossy"):
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.6, 0.3, 0.2, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.15
    return material


def _scene(width, height, tile_size):
    scene = empty_scene(width, height)
    set_world_color(scene, (0.2, 0.22, 0.25))
    add_plane(size=12.0, material=diffuse_material("Floor", (0.7, 0.7, 0.7)))
    add_sphere(location=(-0.8, 0.0, 0.8), radius=0.8, material=_glossy(), smooth=True)
    add_cube(size=1.0, location=(1.2, 0.3, 0.5), material=diffuse_material("Box", (0.2, 0.4, 0.8)))
    add_plane(size=1.2, location=(0.2, -1.2, 0.9), rotation=(1.3, 0, 0), material=_veil())
    add_light("SUN", energy=2.0, rotation=(0.6, 0.2, 0.5))
    add_light("POINT", energy=300.0, location=(-2.0, -2.0, 3.0), shadow_soft_size=0.4)
    add_light(
        "SPOT", energy=500.0, location=(2.5, -2.5, 4.0), rotation=(0.7, 0.0, 0.8), spot_blend=0.3
    )
    add_camera(location=(0.0, -6.0, 3.0), rotation=(math.radians(67), 0.0, 0.0), lens=35.0)
    scene.lucent.aa_samples = 4
    scene.lucent.tile_size = tile_size
    return scene


def _tiled_and_whole(scene, tmp_path, tile_size, stats_file, monkeypatch):
    import json

    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    tiled = render_passes(scene, tmp_path, "tiled")
    tiles = json.loads(stats_file.read_text().splitlines()[-1])["tiles"]
    scene.lucent.tile_size = 65536
    whole = render_passes(scene, tmp_path, "whole")
    scene.lucent.tile_size = tile_size
    return tiled, whole, tiles


def _assert_same_frame(tiled, whole, *, flipped=0.01):
    """Tiles and the whole frame draw each triangle from different (cropped) projections, so
    a point's interpolated position differs in its last bits. Almost every pixel agrees to
    1e-5 of the frame's mean; where a shadow-map tap or a GTAO depth sample lands within that
    of a texel's edge it can read the neighbouring texel, which a dithered caster makes
    another value: at most `flipped` of the pixels, each by at most 3 % of the mean (the mean
    error at most 5e-5 of it). The sun's map fitted to all the receivers the camera sees
    (map_plan._frustum_in_box) has coarser texels than the clamped corners' fit had, and one
    such pixel went from 1.2 % to 2.5 % of the mean, and 0.51 % of the pixels flipped where
    at most 0.5 % had."""
    for name, image in whole.items():
        scale = float(np.abs(image).mean())
        error = np.abs(tiled[name] - image)
        assert error.max() <= 0.03 * scale, name
        assert (error > 1e-5 * scale).mean() <= flipped, name
        print(f"{name}: mean {error.mean() / scale:.1e}, max {error.max() / scale:.1e} of the mean")
        assert error.mean() <= 5e-5 * scale, name


def test_a_frame_in_tiles_is_the_frame_in_one_piece(tmp_path, monkeypatch):
    """96 x 64 in tiles of 40: six tiles; sun cascades, a sized point light, a spot, a
    dithered veil, a glossy sphere, depth of field, the Depth pass: the same frame."""
    scene = _scene(96, 64, 40)
    scene.view_layers[0].use_pass_z = True
    camera = scene.camera.data
    camera.dof.use_dof, camera.dof.focus_distance, camera.dof.aperture_fstop = True, 6.0, 1.4
    tiled, whole, tiles = _tiled_and_whole(
        scene, tmp_path, 40, tmp_path / "stats.jsonl", monkeypatch
    )
    assert tiles == 6
    assert whole["Combined"][..., 0].std() > 0.05  # a varied picture
    _assert_same_frame(tiled, whole)


def test_gtao_and_bloom_across_tiles(tmp_path, monkeypatch):
    """The world's screen-space occlusion reads up to 256 px around a pixel, so each tile is
    drawn with that margin; bloom and the grade run once over the whole frame: 1200 x 40 in
    three tiles (a tile is drawn at least four margins wide) is the frame in one piece."""
    scene = _scene(1200, 40, 64)
    bpy.data.objects.remove(bpy.data.objects["Plane.001"])  # no dithered veil: see above
    scene.camera.data.lens = 12.0
    scene.lucent.world_occlusion = True
    scene.lucent.world_occlusion_method = "SCREEN"
    scene.world.light_settings.distance = 1.0
    scene.lucent.bloom = True
    scene.lucent.bloom_threshold = 0.5
    scene.lucent.color_grade = "SEPIA"
    scene.lucent.aa_samples = 2
    tiled, whole, tiles = _tiled_and_whole(
        scene, tmp_path, 64, tmp_path / "stats.jsonl", monkeypatch
    )
    assert tiles == 3  # 1032 px drawn, 516 of them given, each
    _assert_same_frame(tiled, whole)


def test_a_frame_past_the_texture_limit_renders(tmp_path, capfd):
    """17 000 x 4 px, past the GPU's 16 384 (refused before tiles): a floor under a sun seen
    from above, every pixel the analytic Lambert value; bloom is left out with a warning."""
    import gpu  # noqa: F401  (the limit is read inside the render)

    width = 17000
    scene = empty_scene(width, 4)
    set_world_color(scene, (0.0, 0.0, 0.0))
    add_plane(size=400.0, material=diffuse_material("Floor", (0.8, 0.8, 0.8)))
    add_light("SUN", energy=3.0)
    add_camera(location=(0.0, 0.0, 10.0), ortho_scale=300.0)
    scene.lucent.aa_samples = 1
    scene.lucent.bloom = True
    image = render_passes(scene, tmp_path, "wide")["Combined"]
    captured = capfd.readouterr()
    assert image.shape == (4, width, 4)
    np.testing.assert_allclose(image[..., :3], 0.8 * 3.0 / math.pi, rtol=1e-5)
    assert "bloom and auto exposure are left out" in captured.out + captured.err


@pytest.mark.parametrize("border", [(0.1, 0.8, 0.2, 0.9)])
def test_a_border_in_tiles_is_the_border_in_one_piece(tmp_path, monkeypatch, border):
    """A render border drawn in tiles: its tiles are parts of the border, not the frame."""
    scene = _scene(96, 64, 24)
    render = scene.render
    render.use_border, render.use_crop_to_border = True, True
    render.border_min_x, render.border_max_x, render.border_min_y, render.border_max_y = border
    tiled, whole, tiles = _tiled_and_whole(
        scene, tmp_path, 24, tmp_path / "stats.jsonl", monkeypatch
    )
    assert tiles > 1 and tiled["Combined"].shape == whole["Combined"].shape
    _assert_same_frame(tiled, whole)


def test_the_ambient_occlusion_pass_across_tiles(tmp_path, monkeypatch):
    """The Ambient Occlusion pass runs GTAO for itself where World > Ambient Occlusion is
    off, so its tiles take the same margin: three tiles of 1200 x 40 give the frame's pass."""
    scene = _scene(1200, 40, 64)
    bpy.data.objects.remove(bpy.data.objects["Plane.001"])  # no dithered veil
    scene.camera.data.lens = 12.0
    scene.world.light_settings.distance = 1.0
    scene.view_layers[0].use_pass_ambient_occlusion = True
    scene.lucent.aa_samples = 1
    tiled, whole, tiles = _tiled_and_whole(
        scene, tmp_path, 64, tmp_path / "stats.jsonl", monkeypatch
    )
    assert tiles == 3
    assert whole["Ambient Occlusion"].min() < 0.8  # something is occluded
    # The pass is GTAO's visibility itself, so a depth sample read from the neighbouring texel
    # (above) shows on more of its pixels than on a frame it only dims: measured 2.3 % of
    # them past 1e-5 of the mean, none past 2 %.
    _assert_same_frame(tiled, whole, flipped=0.03)


def test_light_groups_across_tiles(tmp_path, monkeypatch):
    """A light group's pass (core/light_groups.py) in six tiles: the pass in one piece."""
    scene = _scene(96, 64, 40)
    scene.view_layers[0].lightgroups.add(name="sun")
    bpy.data.objects["Sun"].lightgroup = "sun"
    tiled, whole, tiles = _tiled_and_whole(
        scene, tmp_path, 40, tmp_path / "stats.jsonl", monkeypatch
    )
    assert tiles == 6 and "Combined_sun" in whole
    assert 0.05 < whole["Combined_sun"].mean() < whole["Combined"][..., :3].mean()
    _assert_same_frame(tiled, whole)


def test_shadows_once_a_pixel_across_tiles(tmp_path, monkeypatch):
    """Shadows looked up once a pixel (core/shadows/visibility_plan.py): each tile's own
    pixel centres, the same frame (no depth of field: through a lens it is not used)."""
    scene = _scene(96, 64, 40)
    scene.lucent.shadow_evaluation = "PIXEL"
    stats_file = tmp_path / "stats.jsonl"
    tiled, whole, tiles = _tiled_and_whole(scene, tmp_path, 40, stats_file, monkeypatch)
    assert tiles == 6
    assert "shadow_visibility" in stats_file.read_text().splitlines()[-1]
    _assert_same_frame(tiled, whole)
