"""Occlusion culling with a Hi-Z pyramid (issue 12 point 4; thesis 8.2): the draws whose
boxes lie behind the frame's biggest opaque surfaces are not shaded. Pure NumPy.

The gpu module has no occlusion queries, so (as "hierarchical Z" culling does) the occluders'
depth is drawn first, reduced on the GPU to the farthest depth of each HIZ_BLOCK x HIZ_BLOCK
block of pixels, read back (120 x 68 texels at 960 x 540) and tested here: a draw is hidden
where the nearest corner of every one of its boxes is farther than the farthest occluder depth
over the blocks its screen rectangle touches. The occluders' depth is drawn at every AA
sample's own jitter and the blocks keep the farthest over the samples, so the test holds for
each sample's own pixel positions: a culled frame is the unculled frame, bit for bit
(blend_tests/render/test_occlusion_culling.py). The rectangles are widened by the samples'
largest offset and a pixel for rasterisation's rounding.

What occludes: opaque surfaces (no dithered or blended alpha, whose depth has holes; no
parallax relief, whose drawn depth is deeper than its mesh) whose box covers at least
OCCLUDER_MIN_AREA of the frame, the nearest OCCLUDERS_MAX of them: big, near surfaces hide
the most for the least drawing."""

from dataclasses import dataclass

import numpy as np

from .culling import clip_corners
from .limits import OCCLUDERS_MAX

HIZ_BLOCK = 8  # pixels a side of the pyramid's finest texel
# Fewer instances drawn: the pre-pass and its read-back cost more than they save.
OCCLUSION_MIN_DRAWS = 16
OCCLUDER_MIN_AREA = 0.02  # of the frame's pixels, covered by an occluder's box
# Window depths are compared in float32 from the GPU against float64 here: a box is hidden
# only where it is farther than the occluders by more than this.
DEPTH_EPSILON = 1e-6
NEAR_W = 1e-6  # a corner with clip w below this is at or behind the camera: never hidden


@dataclass(frozen=True)
class OcclusionPlan:
    occluders: tuple  # indices into the frame's draws, nearest first
    box_draws: np.ndarray  # (n,) the draw each tested box belongs to
    rects: np.ndarray  # (n, 4) int: the box's pixel rectangle x0, y0, x1, y1 (inclusive)
    nearest: np.ndarray  # (n,) its nearest window depth
    testable: np.ndarray  # (n,) bool: in front of the camera and on the frame
    draw_count: int
    width: int
    height: int

    @property
    def hiz_size(self) -> tuple:
        return (-(-self.width // HIZ_BLOCK), -(-self.height // HIZ_BLOCK))


def screen_boxes(boxes_min, boxes_max, matrices, view_projection, width, height, margin):
    """Per box (object-space bounds, object-to-world matrices): its pixel rectangle (x0, y0,
    x1, y1, widened by `margin` pixels, on the frame), its nearest window depth and whether it
    can be tested (every corner in front of the camera, the rectangle on the frame)."""
    clip = clip_corners(boxes_min, boxes_max, matrices, np.asarray(view_projection, np.float64))
    w = clip[..., 3]
    in_front = (w > NEAR_W).all(axis=1)
    safe_w = np.where(w > NEAR_W, w, 1.0)
    ndc = clip[..., :3] / safe_w[..., None]
    x = (ndc[..., 0] * 0.5 + 0.5) * width
    y = (ndc[..., 1] * 0.5 + 0.5) * height
    nearest = (ndc[..., 2] * 0.5 + 0.5).min(axis=1)
    x0 = np.floor(x.min(axis=1) - margin)
    x1 = np.floor(x.max(axis=1) + margin)
    y0 = np.floor(y.min(axis=1) - margin)
    y1 = np.floor(y.max(axis=1) + margin)
    on_frame = (x1 >= 0) & (y1 >= 0) & (x0 < width) & (y0 < height)
    rects = np.stack(
        [
            np.clip(x0, 0, width - 1),
            np.clip(y0, 0, height - 1),
            np.clip(x1, 0, width - 1),
            np.clip(y1, 0, height - 1),
        ],
        axis=1,
    ).astype(np.int64)
    return rects, nearest, in_front & on_frame


def plan_occlusion(snapshot, draws, view_projection, width, height, margin, alpha_free):
    """The frame's OcclusionPlan, or None where it would not pay (too few draws, no surface
    big enough to hide others). `alpha_free(draw)`: whether a draw may occlude."""
    if sum(len(draw.instances) or 1 for draw in draws) < OCCLUSION_MIN_DRAWS:
        return None  # counted in instances: an instanced draw can be left in part
    box_draws, matrices, lows, highs = [], [], [], []
    for index, draw in enumerate(draws):
        mesh = snapshot.meshes[draw.mesh_key]
        for instance in draw.instances or (draw.instance_index,):
            box_draws.append(index)
            matrices.append(snapshot.instances[instance].matrix_world)
            lows.append(mesh.bounds_min)
            highs.append(mesh.bounds_max)
    box_draws = np.array(box_draws)
    rects, nearest, testable = screen_boxes(
        np.reshape(lows, (-1, 3)),
        np.reshape(highs, (-1, 3)),
        np.reshape(matrices, (-1, 4, 4)),
        view_projection,
        width,
        height,
        margin,
    )
    area = (rects[:, 2] - rects[:, 0] + 1) * (rects[:, 3] - rects[:, 1] + 1)
    big = testable & (area >= OCCLUDER_MIN_AREA * width * height)
    occluders = []
    for box in np.flatnonzero(big):
        index = int(box_draws[box])
        draw = draws[index]
        if not draw.instances and alpha_free(draw) and index not in occluders:
            occluders.append(index)
            if len(occluders) == OCCLUDERS_MAX:
                break
    if not occluders:
        return None
    return OcclusionPlan(
        occluders=tuple(occluders),
        box_draws=box_draws,
        rects=rects,
        nearest=nearest,
        testable=testable,
        draw_count=len(draws),
        width=width,
        height=height,
    )


def kept_instances(plan: OcclusionPlan, draws, hidden, hidden_boxes) -> dict:
    """{draw index: the instances it keeps} of the instanced draws left partly hidden
    (`hidden`, `hidden_boxes`: occluded_draws'); a draw's boxes are consecutive, in the order
    of its instances (plan_occlusion)."""
    bounds = np.searchsorted(plan.box_draws, np.arange(len(draws) + 1))
    kept = {}
    for index, draw in enumerate(draws):
        if not draw.instances or hidden[index]:
            continue
        boxes = hidden_boxes[bounds[index] : bounds[index + 1]]
        if boxes.any():
            kept[index] = tuple(i for i, box in zip(draw.instances, boxes, strict=True) if not box)
    return kept


def range_max_table(level0) -> np.ndarray:
    """(ky, kx, h, w): the farthest depth over the 2**ky x 2**kx texels from each texel of the
    read-back level ((h, w)), windows past the edge clamped to it: a sparse table, so the
    farthest over any rectangle is the farthest of four windows, exactly (a 2 x 2 query of a
    mip pyramid would read the far plane of texels the rectangle does not touch)."""
    level0 = np.asarray(level0, np.float64)
    h, w = level0.shape
    ky_count, kx_count = int(h).bit_length(), int(w).bit_length()
    table = np.empty((ky_count, kx_count, h, w))
    table[0, 0] = level0
    rows, columns = np.arange(h), np.arange(w)
    for kx in range(1, kx_count):
        step = np.minimum(columns + (1 << (kx - 1)), w - 1)
        table[0, kx] = np.maximum(table[0, kx - 1], table[0, kx - 1][:, step])
    for ky in range(1, ky_count):
        step = np.minimum(rows + (1 << (ky - 1)), h - 1)
        table[ky] = np.maximum(table[ky - 1], table[ky - 1][:, step])
    return table


def occluded_draws(plan: OcclusionPlan, level0) -> tuple:
    """((draws,) bool: every box of the draw hidden, (boxes,) bool: the box hidden) behind
    the occluders, from the read-back level ((h, w), rows bottom-up as the frame's); an
    instanced draw's boxes are its instances'."""
    table = range_max_table(level0)
    x0, y0, x1, y1 = (plan.rects // HIZ_BLOCK).T  # in the level's texels, inclusive
    ky = np.floor(np.log2(y1 - y0 + 1)).astype(np.int64)
    kx = np.floor(np.log2(x1 - x0 + 1)).astype(np.int64)
    y_last, x_last = y1 - (1 << ky) + 1, x1 - (1 << kx) + 1
    farthest = np.maximum.reduce(
        [
            table[ky, kx, y0, x0],
            table[ky, kx, y_last, x0],
            table[ky, kx, y0, x_last],
            table[ky, kx, y_last, x_last],
        ]
    )
    hidden_box = plan.testable & (plan.nearest > farthest + DEPTH_EPSILON)
    visible = np.zeros(plan.draw_count, bool)
    np.logical_or.at(visible, plan.box_draws, ~hidden_box)
    return ~visible, hidden_box
