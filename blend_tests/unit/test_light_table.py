"""Frames with many lights (core/light_table.py, core/light_grid.py): each light's reach, the
grid's lists against a brute-force test of every light against every cell, the lists being
conservative for any point in a cell, and the light table's layout decoded back."""

import math

import numpy as np
import pytest

from devkit import synthetic as syn
from lucent.core import light_grid, limits
from lucent.core.blocks import LIGHT_RECORD, LIGHTS, light_records, pack_lights
from lucent.core.light_table import (
    LightPlan,
    cached_light_plan,
    light_reach,
    mask_slots,
    pack_light_table,
    plan_lights,
    reach_sq,
    write_shadow_rows,
)
from lucent.core.plan import plan_frame
from lucent.reference.lights import light_reach_window


def _lights(count, rng, spread=10.0, power=(5.0, 50.0)):
    return [
        syn.point_light(
            (*rng.uniform(-spread, spread, 2), rng.uniform(0.2, 2.0)),
            power=float(rng.uniform(*power)),
            shadow=False,
        )
        for _ in range(count)
    ]


def test_reach_from_the_threshold_custom_distance_and_suns():
    lights = [syn.point_light((0, 0, 1), power=100.0), syn.sun_light(), syn.point_light((1, 0, 1))]
    lights[2].cutoff_distance = 3.0
    reach = light_reach(lights, 0.01, thresholded=True)
    # A white surface facing the light at its reach gets the threshold: I / (pi d^2) = t.
    intensity = float(np.max(lights[0].intensity))
    assert intensity / (math.pi * reach[0] ** 2) == pytest.approx(0.01)
    assert reach[1] == math.inf and reach[2] == 3.0
    # Up to the uniform block's lights only a Custom Distance limits a light.
    unthresholded = light_reach(lights, 0.01, thresholded=False)
    assert unthresholded[0] == math.inf and unthresholded[2] == 3.0
    assert light_reach(lights, 0.0, thresholded=True)[0] == math.inf
    np.testing.assert_array_equal(reach_sq([2.0, math.inf]), [4.0, 0.0])


def test_the_window_is_whole_inside_and_nothing_past_the_reach():
    reach = 2.0
    d = np.array([0.0, 1.0, reach / math.sqrt(2.0), 1.7, reach, 2.5])
    points = np.stack([d, np.zeros_like(d), np.zeros_like(d)], axis=1)
    window = light_reach_window(reach * reach, (0.0, 0.0, 0.0), points)
    np.testing.assert_allclose(window[:3], 1.0)
    assert 0.0 < window[3] < 1.0 and window[4] == 0.0 and window[5] == 0.0
    np.testing.assert_allclose(window[3], reach**2 / 1.7**2 - 1.0)
    # Continuous at the reach; no reach (0) is the whole light anywhere.
    near = light_reach_window(reach * reach, (0.0, 0.0, 0.0), [[reach * (1 - 1e-9), 0, 0]])
    assert near[0] == pytest.approx(0.0, abs=1e-8)
    assert light_reach_window(0.0, (0, 0, 0), [[1e6, 0, 0]])[0] == 1.0


@pytest.mark.parametrize("extent", [(10.0, 10.0, 10.0), (20.0, 20.0, 0.01), (1.0, 30.0, 2.0)])
def test_cells_fill_the_box_up_to_the_budget(extent):
    side = light_grid.cell_size(extent, 512)
    dims = np.maximum(np.ceil(np.array(extent) / side), 1)
    assert dims.prod() <= 512
    # A slightly smaller cell would pass the budget: the grid is as fine as it may be.
    finer = np.maximum(np.ceil(np.array(extent) / (side * 0.999)), 1)
    assert finer.prod() > 512 or side == pytest.approx(max(extent) / 512)


def _brute_lists(grid, positions, reach):
    """Every light against every cell: the widened sphere against the cell's box."""
    lists = []
    for c in range(int(np.prod(grid.dims))):
        x = c % grid.dims[0]
        y = (c // grid.dims[0]) % grid.dims[1]
        z = c // (grid.dims[0] * grid.dims[1])
        lo = grid.origin + grid.cell * np.array([x, y, z])
        nearest = np.clip(positions, lo, lo + grid.cell)
        gap_sq = ((positions - nearest) ** 2).sum(axis=1)
        widened = (
            reach * (1 + light_grid.GRID_REACH_MARGIN) + light_grid.GRID_CELL_MARGIN * grid.cell
        )
        lists.append(np.flatnonzero(~np.isfinite(reach) | (gap_sq <= widened**2)))
    return lists


def test_grid_lists_are_every_light_touching_each_cell_in_order():
    rng = np.random.default_rng(3)
    positions = rng.uniform(-6, 6, (150, 3))
    reach = rng.uniform(0.3, 3.0, 150)
    reach[[4, 77]] = np.inf  # suns reach every cell
    grid = light_grid.build_light_grid(positions, reach, (-5, -5, -1), (5, 5, 1), cells=300)
    assert np.prod(grid.dims) <= 300
    for c, expected in enumerate(_brute_lists(grid, positions, reach)):
        got = grid.entries[grid.first[c] : grid.first[c] + grid.counts[c]]
        np.testing.assert_array_equal(got, expected)
        assert {4, 77} <= set(got.tolist())


def test_every_light_reaching_a_point_is_in_its_cell():
    rng = np.random.default_rng(5)
    positions = rng.uniform(-4, 4, (400, 3))
    reach = rng.uniform(0.2, 2.5, 400)
    lo, hi = np.array([-3.0, -3.0, -0.5]), np.array([3.0, 3.0, 0.5])
    grid = light_grid.build_light_grid(positions, reach, lo, hi)
    points = rng.uniform(lo, hi, (3000, 3))
    cells = light_grid.cell_of(grid, points)
    assert (cells >= 0).all()
    for point, cell in zip(points, cells, strict=True):
        listed = set(grid.entries[grid.first[cell] : grid.first[cell] + grid.counts[cell]].tolist())
        reaching = np.flatnonzero(((positions - point) ** 2).sum(axis=1) < reach**2)
        assert set(reaching.tolist()) <= listed
    assert (light_grid.cell_of(grid, [[0.0, 0.0, 5.0], [-9.0, 0.0, 0.0]]) == -1).all()


def test_no_grid_where_no_light_has_a_reach():
    assert (
        light_grid.build_light_grid(np.zeros((3, 3)), np.full(3, np.inf), (-1,) * 3, (1,) * 3)
        is None
    )


def test_the_table_holds_records_shadows_cells_and_lists():
    rng = np.random.default_rng(7)
    lights = _lights(limits.UNIFORM_LIGHTS_MAX + 6, rng)
    boxes = np.array([[[-10, -10, 0], [10, 10, 0.1]]] * 4, float).repeat(4, axis=1)
    plan = plan_lights(lights, boxes, syn.settings())
    assert plan.table and plan.grid is not None and np.isfinite(plan.reach).all()
    texels, layout = pack_light_table(lights, plan, 4)
    write_shadow_rows(texels, lights, None)
    assert texels.shape[1] == limits.LIGHT_TABLE_WIDTH
    flat = texels.reshape(-1, 4)
    records = light_records(lights, 4, reach_sq(plan.reach))
    for i in (0, 33, len(lights) - 1):
        record = flat[i * limits.LIGHT_RECORD_TEXELS : (i + 1) * limits.LIGHT_RECORD_TEXELS]
        np.testing.assert_array_equal(record[: len(LIGHT_RECORD)], records[i])
        assert record[-2, 0] == -1.0  # no shadow map
        assert record[2, 3] == np.float32(plan.reach[i] ** 2)
    assert layout.cells_first == len(lights) * limits.LIGHT_RECORD_TEXELS
    grid = plan.grid
    for c in (0, len(grid.counts) // 2, len(grid.counts) - 1):
        first, count = flat[layout.cells_first + c, :2].astype(int)
        entries = flat[layout.lists_first :].ravel()[first : first + count].astype(int)
        np.testing.assert_array_equal(entries, grid.entries[grid.first[c] : grid.first[c] + count])
    # The light block keeps the count and the grid, not the records.
    block = pack_lights(lights, (0.1, 0.2, 0.3), 4, reach_sq(plan.reach), layout)
    offsets = np.cumsum([0] + [np.prod(m.shape) for m in LIGHTS.members])
    named = {
        m.name: block[a:b]
        for m, a, b in zip(LIGHTS.members, offsets[:-1], offsets[1:], strict=True)
    }
    assert not named["position_kind"].any()
    np.testing.assert_allclose(named["ambient_count"], (0.1, 0.2, 0.3, len(lights)), rtol=1e-6)
    np.testing.assert_allclose(named["grid_origin"][:3], grid.origin, rtol=1e-6)
    assert named["grid_dims"][3] == 1.0 and tuple(named["grid_dims"][:3]) == grid.dims
    assert tuple(named["grid_lists"][:2]) == (layout.cells_first, layout.lists_first)


def test_a_frame_past_the_block_reads_the_table_and_keeps_a_slot_for_it():
    rng = np.random.default_rng(9)
    few = syn.demo_snapshot(_lights(limits.UNIFORM_LIGHTS_MAX, rng))
    many = syn.demo_snapshot(_lights(limits.UNIFORM_LIGHTS_MAX + 1, rng))
    assert mask_slots(few.lights) == limits.MASK_LIGHTS_MAX
    assert mask_slots(many.lights) == limits.MASK_LIGHTS_MAX - 1
    frame = plan_frame(few, syn.camera(), syn.settings()).frame
    assert not frame.lights.table and frame.lights.grid is None
    assert np.isinf(frame.lights.reach).all()  # up to the block: every light everywhere
    assert not frame.draws[0].variant.light_table
    frame = plan_frame(many, syn.camera(), syn.settings()).frame
    assert frame.lights.table and frame.lights.grid is not None
    variant = frame.draws[0].variant
    assert variant.light_table and variant.light_kinds is None
    units = {name: unit for unit, _t, name in variant.samplers()}
    assert units["light_table"] == limits.SURFACE_SAMPLER_LIGHT_TABLE
    assert "LUCENT_LIGHT_TABLE" in variant.defines()
    brute = plan_frame(many, syn.camera(), syn.settings(light_culling="NONE")).frame
    assert brute.lights.table and not brute.lights.lists  # its grid: the far field only
    np.testing.assert_array_equal(brute.lights.reach, frame.lights.reach)


def test_lights_reaching_too_far_are_read_everywhere_with_a_warning(monkeypatch):
    monkeypatch.setattr(light_grid, "LIGHT_GRID_ENTRIES_MAX", 10)
    rng = np.random.default_rng(11)
    lights = _lights(limits.UNIFORM_LIGHTS_MAX + 1, rng)
    plan = plan_lights(lights, np.zeros((1, 8, 3)) + [[1.0, 1.0, 1.0]], syn.settings())
    assert plan.grid is None and "too far" in plan.warnings[0]
    assert isinstance(plan, LightPlan)


def test_the_light_plan_lives_with_its_snapshot():
    """The viewport keeps its snapshot over redraws: its grid is built once, and anew for a
    changed snapshot (a copy with the world's suns) or other settings."""
    rng = np.random.default_rng(13)
    snapshot = syn.demo_snapshot(_lights(limits.UNIFORM_LIGHTS_MAX + 1, rng))
    settings = syn.settings()
    first = cached_light_plan(snapshot, settings)
    assert cached_light_plan(snapshot, settings) is first
    assert cached_light_plan(snapshot, syn.settings(light_threshold=0.02)) is not first
    copy = snapshot.replace(lights=[*snapshot.lights, syn.sun_light()])
    assert not copy.derived
    assert len(cached_light_plan(copy, settings).reach) == len(copy.lights)


def test_the_far_field_sums_what_the_windows_cull():
    """Against each light's twin (reference/lights.py light_sample, light_reach_window) at
    every cell centre: point, spot and area lights, soft and not."""
    from lucent.core.blocks import KIND_CODES
    from lucent.core.light_far_field import far_field, grid_nodes
    from lucent.reference.lights import light_sample

    rng = np.random.default_rng(17)
    lights = _lights(12, rng, spread=4.0)
    lights[3].kind, lights[3].spot_cos_half, lights[3].spot_smooth = "SPOT", 0.5, 0.2
    lights[3].spot_frame = np.eye(3)  # pointing down -z: rows of R^T / scale
    lights[5].kind = "AREA"
    lights[7].soft_radius_sq = 0.04
    reach = light_reach(lights, 0.01, True)
    r2 = reach_sq(reach)
    culled = np.ones(len(lights), bool)
    culled[2] = False  # a Custom Distance: its cut stays cut
    far = far_field(lights, r2, culled, (-3, -3, 0), (3, 3, 1), cells=64)
    centres = grid_nodes(far.origin, far.cell, far.dims)
    cube, S, rgb = np.zeros((len(centres), 6)), np.zeros(len(centres)), np.zeros((len(centres), 3))
    for i in np.flatnonzero(culled):
        light = lights[i]
        s = light_sample(
            KIND_CODES[light.kind],
            light.position,
            light.axis,
            light.soft_radius_sq,
            light.intensity,
            (light.spot_cos_half, light.spot_smooth),
            light.spot_frame,
            centres,
        )
        e = s.irradiance * (1.0 - light_reach_window(r2[i], light.position, centres))[:, None]
        sides = np.concatenate([np.maximum(s.L, 0.0), np.maximum(-s.L, 0.0)], axis=1)
        cube += e.mean(axis=1)[:, None] * sides[:, [0, 3, 1, 4, 2, 5]]  # +x -x +y -y +z -z
        S += e.mean(axis=1)
        rgb += e
    np.testing.assert_allclose(far.texels[:, 0], cube[:, :4], rtol=1e-5, atol=1e-9)
    np.testing.assert_allclose(far.texels[:, 1, :2], cube[:, 4:], rtol=1e-5, atol=1e-9)
    np.testing.assert_allclose(far.texels[:, 1, 2], S, rtol=1e-5, atol=1e-9)
    np.testing.assert_allclose(far.texels[:, 2, :3], rgb, rtol=1e-5, atol=1e-9)
    assert np.prod(np.array(far.dims) - 1) <= 64 and (S > 0).sum() > len(S) // 2
