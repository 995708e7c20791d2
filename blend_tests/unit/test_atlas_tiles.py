"""The shadow atlas's tiles (shadows/atlas_tiles.py): packing, the screen-size fit, the plan."""

from dataclasses import replace

import numpy as np
import pytest

from devkit import synthetic as syn
from lucent.core import limits
from lucent.core.shadows.atlas_tiles import (
    SHADOW_TILE_MIN,
    pack_tiles,
    texels_needed,
    tile_size_for,
)
from lucent.core.shadows.cube_faces import CUBE_AXES, CUBE_FACES
from lucent.core.shadows.map_plan import look_at, plan_shadows


def _occupancy(tiles, page, pages):
    """Each texel's count of tiles covering it, per page (a texel per 64 x 64 cell)."""
    grid = np.zeros((pages, page // SHADOW_TILE_MIN, page // SHADOW_TILE_MIN), dtype=int)
    for p, x, y, size in tiles:
        if size:
            c, n = x // SHADOW_TILE_MIN, size // SHADOW_TILE_MIN
            assert x % size == 0 and y % size == 0  # aligned to its size
            assert 0 <= x and x + size <= page and 0 <= y and y + size <= page
            grid[p, y // SHADOW_TILE_MIN : y // SHADOW_TILE_MIN + n, c : c + n] += 1
    return grid


def test_tiles_fill_the_pages_without_overlap_or_gaps():
    rng = np.random.default_rng(3)
    sizes = list(2 ** rng.integers(6, 12, 90)) + [0, 0, 0]  # 64 .. 2048, and empty faces
    tiles, pages, reduced = pack_tiles(sizes, 2048, 48)
    assert not reduced and all(t[3] == s for t, s in zip(tiles, sizes, strict=True))
    assert all(t == (-1, 0, 0, 0) for t, s in zip(tiles, sizes, strict=True) if s == 0)
    grid = _occupancy(tiles, 2048, pages)
    assert grid.max() == 1  # no texel holds two maps
    assert pages == -(-sum(s * s for s in sizes) // 2048**2)  # the fewest pages that hold them
    assert grid[:-1].min() == 1  # every page but the last is full


def test_tiles_past_the_pages_are_halved_largest_first():
    tiles, pages, reduced = pack_tiles([2048] * 10 + [256] * 4, 2048, 4)
    assert reduced and pages == 4
    # Halved one at a time, the last first, until their area fits: one whole page and nine
    # quarters (two whole would leave no room for the small ones, which keep their texels).
    assert [t[3] for t in tiles] == [2048] + [1024] * 9 + [256] * 4
    assert _occupancy(tiles, 2048, pages).max() == 1
    assert pack_tiles([2048] * 4, 2048, 4)[2] is False


def test_tile_sizes_are_powers_of_two_within_the_bounds():
    assert tile_size_for(1.0, 2048) == SHADOW_TILE_MIN
    assert tile_size_for(300.0, 2048) == 512
    assert tile_size_for(512.0, 2048) == 512
    assert tile_size_for(5000.0, 2048) == 2048
    assert tile_size_for(float("inf"), 1024) == 1024


def test_the_texels_follow_the_pixels_of_the_receivers():
    camera = syn.camera(width=640, height=480, eye=(0.0, -30.0, 20.0))
    light = np.array([0.0, 0.0, 3.0])
    points = np.array([[x, y, 0.0] for x in (-2.0, 2.0) for y in (-2.0, 2.0)])
    far = texels_needed(light, 2.0 / 4096, 4096, points, camera)
    # Twice the pixels, twice the texels; a nearer camera, more.
    assert texels_needed(light, 2.0 / 4096, 4096, points, replace(camera, height=960)) == 2 * far
    near = syn.camera(width=640, height=480, eye=(0.0, -15.0, 10.0))
    assert texels_needed(light, 2.0 / 4096, 4096, points, near) > far
    # The ratio itself: a texel at r from the light against a pixel at depth z.
    view = camera.view_matrix
    z = -(points @ view[:3, :3].T + view[:3, 3])[:, 2]
    r = np.linalg.norm(points - light, axis=1)
    texels = (r / z).max() * 2.0 * 0.5 * 480 * camera.projection_matrix[1, 1]
    assert far == tile_size_for(texels, 4096)
    behind = np.vstack([points, [[0.0, -31.0, 20.0]]])  # a receiver beside the eye
    assert texels_needed(light, 2.0 / 4096, 4096, behind, camera) == 4096


def test_the_cube_faces_axes_are_the_maps_views():
    for (forward, up), axes in zip(CUBE_FACES, CUBE_AXES, strict=True):
        view = look_at(np.zeros(3), forward, up)
        np.testing.assert_allclose(view[0, :3], axes[0], atol=1e-15)
        np.testing.assert_allclose(view[1, :3], axes[1], atol=1e-15)
        np.testing.assert_allclose(-view[2, :3], axes[2], atol=1e-15)


def _plan(lights, camera, size=2048, screen=False):
    snapshot = syn.demo_snapshot(lights)
    return plan_shadows(
        snapshot,
        camera.projection_matrix @ camera.view_matrix,
        range(len(snapshot.instances)),
        size,
        None,
        camera.view_matrix,
        camera if screen else None,
    )


def test_by_screen_size_a_distant_view_gets_fewer_texels():
    light = syn.point_light((0.0, 0.0, 3.0))
    camera = syn.camera(width=320, height=240, eye=(0.0, -40.0, 25.0))
    fixed = _plan([light], camera)
    fitted = _plan([light], camera, screen=True)
    empty = set(fixed.skipped_faces[0])
    assert empty and fixed.pages == 6 - len(empty)  # an empty face takes no texels
    for k, (a, b) in enumerate(zip(fixed.layers, fitted.layers, strict=True)):
        assert a.tile[3] == (0 if k in empty else 2048)
        if k not in empty:
            assert SHADOW_TILE_MIN <= b.tile[3] < 2048
            assert b.texel_scale == pytest.approx(2.0 / b.tile[3])
    # Pages as wide as the largest tile: no Map Size page for maps of a few texels.
    widest = max(layer.tile[3] for layer in fitted.layers)
    assert fitted.page_size == widest < 2048 and not fitted.reduced
    assert fitted.pages * widest**2 == sum(layer.tile[3] ** 2 for layer in fitted.layers)


def _ring(count, radius=4.0, height=4.0):
    return [
        syn.point_light((radius * np.cos(a), radius * np.sin(a), height), name=f"P{k}")
        for k, a in enumerate(np.linspace(0.0, 2.0 * np.pi, count, endpoint=False))
    ]


def test_pages_widen_before_tiles_are_halved():
    # 64 lights' faces seen from afar: small tiles, more of them than 48 pages of their width.
    far = syn.camera(width=160, height=90, eye=(0.0, -60.0, 40.0))
    layout = _plan(_ring(64), far, screen=True)
    widest = max(layer.tile[3] for layer in layout.layers)
    tiles = [layer.tile for layer in layout.layers]
    assert sum(1 for t in tiles if t[3]) > limits.MAX_SHADOW_PAGES
    assert widest < layout.page_size < 2048 and not layout.reduced
    assert _occupancy(tiles, layout.page_size, layout.pages).max() == 1


def test_64_shadowed_point_lights_all_get_maps():
    layout = _plan(_ring(64), syn.camera(width=960, height=540))
    assert not layout.dropped and len(layout.first_layer) == 64
    assert len(layout.maps) == 64 and len(layout.layers) == 384 <= limits.MAX_SHADOW_TILES
    assert layout.pages <= limits.MAX_SHADOW_PAGES and layout.reduced  # halved to fit
    tiles = [layer.tile for layer in layout.layers]
    assert _occupancy(tiles, layout.page_size, layout.pages).max() == 1


def test_a_light_past_the_limits_leaves_nothing_behind():
    layout = _plan(_ring(65), syn.camera(width=960, height=540))
    assert layout.dropped == ["P64"] and 64 not in layout.first_layer
    assert set(layout.skipped_faces) == set(layout.first_layer)  # none for the dropped light
