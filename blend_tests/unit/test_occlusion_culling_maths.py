"""Occlusion culling's CPU side (lucent/core/occlusion_culling.py), without Blender: the
range-max table against brute force, and which boxes the test hides."""

import numpy as np

from lucent.core.occlusion_culling import (
    HIZ_BLOCK,
    OcclusionPlan,
    occluded_draws,
    range_max_table,
    screen_boxes,
)


def test_the_range_max_table_is_the_brute_force_maximum():
    rng = np.random.default_rng(3)
    level = rng.random((9, 14))
    table = range_max_table(level)
    for _ in range(300):
        y0, y1 = sorted(rng.integers(0, 9, 2))
        x0, x1 = sorted(rng.integers(0, 14, 2))
        ky, kx = int(np.log2(y1 - y0 + 1)), int(np.log2(x1 - x0 + 1))
        windows = [
            table[ky, kx, y, x] for y in (y0, y1 - (1 << ky) + 1) for x in (x0, x1 - (1 << kx) + 1)
        ]
        assert max(windows) == level[y0 : y1 + 1, x0 : x1 + 1].max()


def _plan(rects, nearest, box_draws, testable=None):
    rects = np.asarray(rects) * HIZ_BLOCK
    n = len(rects)
    return OcclusionPlan(
        occluders=(0,),
        box_draws=np.asarray(box_draws),
        rects=rects,
        nearest=np.asarray(nearest, np.float64),
        testable=np.ones(n, bool) if testable is None else np.asarray(testable),
        draw_count=max(box_draws) + 1,
        width=8 * HIZ_BLOCK,
        height=8 * HIZ_BLOCK,
    )


def test_a_draw_is_hidden_only_where_all_its_boxes_are_behind_the_occluders():
    level = np.ones((8, 8))
    level[2:6, 2:6] = 0.5  # an occluder at depth 0.5 over the middle
    plan = _plan(
        rects=[(2, 2, 5, 5), (2, 2, 5, 5), (3, 3, 6, 4), (2, 2, 3, 3), (1, 1, 1, 1), (3, 3, 4, 4)],
        nearest=[0.6, 0.4, 0.6, 0.7, 0.9, 0.6],
        box_draws=[0, 1, 2, 3, 3, 4],
        testable=[True, True, True, True, True, False],
    )
    hidden, hidden_boxes = occluded_draws(plan, level)
    # 0: behind, inside; 1: in front; 2: reaches past the occluder; 3: one box of two sticks
    # out; 4: not testable (a corner behind the camera).
    np.testing.assert_array_equal(hidden, [True, False, False, False, False])
    # Per box (an instanced draw keeps the boxes that are not hidden): draw 3's first is.
    np.testing.assert_array_equal(hidden_boxes, [True, False, False, True, False, False])


def test_screen_boxes_widen_by_the_margin_and_clip_to_the_frame():
    near, far = 0.1, 100.0  # a 90 degree perspective frustum, GL's depth
    view_projection = np.zeros((4, 4))
    view_projection[0, 0] = view_projection[1, 1] = 1.0
    view_projection[2, 2:] = -(far + near) / (far - near), -2.0 * far * near / (far - near)
    view_projection[3, 2] = -1.0
    boxes_min, boxes_max = np.array([[-0.5, -0.5, -0.5]]), np.array([[0.5, 0.5, 0.5]])
    matrices = np.eye(4)[None].copy()
    matrices[0, 2, 3] = -4.0  # 4 m in front
    rects, nearest, testable = screen_boxes(
        boxes_min, boxes_max, matrices, view_projection, 64, 64, 2.0
    )
    # x in [-0.5 / 3.5, 0.5 / 3.5] of the half-width at the nearest face: pixels 27.4 ... 36.6.
    assert testable[0] and tuple(rects[0]) == (25, 25, 38, 38)
    # The nearest face, 3.5 m away, in window depth.
    ndc = (-(far + near) / (far - near) * -3.5 - 2.0 * far * near / (far - near)) / 3.5
    assert np.isclose(nearest[0], ndc * 0.5 + 0.5)
    matrices[0, 2, 3] = 0.2  # straddling the camera
    assert not screen_boxes(boxes_min, boxes_max, matrices, view_projection, 64, 64, 2.0)[2][0]


def test_a_partly_hidden_instanced_draw_keeps_the_instances_in_sight():
    from types import SimpleNamespace

    from lucent.core.occlusion_culling import kept_instances

    draws = [
        SimpleNamespace(instances=()),  # one box
        SimpleNamespace(instances=(4, 5, 6)),  # three boxes, the middle one hidden
        SimpleNamespace(instances=(7, 8)),  # every box hidden: the draw is left out whole
        SimpleNamespace(instances=(9, 10)),  # none hidden: kept as it is
    ]
    plan = _plan(rects=[(0, 0, 1, 1)] * 8, nearest=[0.5] * 8, box_draws=[0, 1, 1, 1, 2, 2, 3, 3])
    hidden_boxes = np.array([False, False, True, False, True, True, False, False])
    hidden = np.array([False, False, True, False])
    assert kept_instances(plan, draws, hidden, hidden_boxes) == {1: (4, 6)}
