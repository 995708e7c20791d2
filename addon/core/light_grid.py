"""The light grid: a box around what a frame draws, cut into cubic cells, each listing the
lights whose reach touches it. It lives in world space (a clustered light list), so one grid
serves every camera of the frame: the AA samples' jitter, the lens samples of depth of field,
motion blur's steps, and the viewport's redraws while only the view moves. Pure NumPy.

The lists are conservative: a light whose reach touches a cell is in its list, and a shaded
point outside the box reads every light (lights_data.glsl light_grid_range).
"""

from dataclasses import dataclass

import numpy as np

from .limits import LIGHT_GRID_CELLS, LIGHT_GRID_ENTRIES_MAX

# A light's reach is widened by this share of itself and of a cell before the cells are
# tested, so float32 rounding on the GPU (a point's cell, its distance) never culls a light
# that reaches it: the GPU's relative error is ~1e-7.
GRID_REACH_MARGIN = 1e-4
GRID_CELL_MARGIN = 1e-3


@dataclass(frozen=True)
class LightGrid:
    origin: np.ndarray  # (3,) the box's lowest corner
    cell: float  # the cells' side
    dims: tuple  # cells along x, y, z (x fastest in the cell index)
    first: np.ndarray  # (cells,) int: each cell's first entry
    counts: np.ndarray  # (cells,) int: each cell's lights
    entries: np.ndarray  # (entries,) int: light indices, cell by cell, ascending in each


def cell_size(extent, cells=LIGHT_GRID_CELLS) -> float:
    """The side of the cubic cells of a box of `extent` that gives it the most cells up to
    `cells` (a flat box gets one layer, so a floor under many lights still gets its cells)."""
    extent = np.maximum(np.asarray(extent, np.float64), 0.0)
    largest = float(extent.max())

    def count(side):
        return float(np.prod(np.maximum(np.ceil(extent / side), 1.0)))

    low, high = largest / cells, largest  # count(low) >= cells, count(high) == 1
    for _ in range(60):
        middle = np.sqrt(low * high)
        low, high = (middle, high) if count(middle) > cells else (low, middle)
    return high


def cube_cells(lo, hi, cells) -> tuple:
    """(side, dims (3,) int): the cubic cells of the box [lo, hi], as many as fit `cells`."""
    side = cell_size(hi - lo, cells)
    return side, np.maximum(np.ceil((hi - lo) / side), 1).astype(np.int64)


def cell_coordinates(dims) -> np.ndarray:
    """(prod(dims), 3) int: each index's (x, y, z), x fastest (lights_data.glsl's order)."""
    dims = np.asarray(dims, np.int64)
    index = np.arange(int(dims.prod()))
    return np.stack(
        [index % dims[0], (index // dims[0]) % dims[1], index // (dims[0] * dims[1])], 1
    )


def _axis_gaps(positions, lo, side, dims) -> list:
    """Per axis, (lights, cells) float32: the squared distance from each light to each slab of
    cells along that axis (0 inside it); a cell's distance squared is the three slabs' sum."""
    gaps = []
    for axis in range(3):
        start = lo[axis] + side * np.arange(dims[axis])
        p = positions[:, axis, None]
        gap = np.maximum(np.maximum(start - p, p - (start + side)), 0.0)
        gaps.append((gap * gap).astype(np.float32))
    return gaps


# Cells tested together against every light (a (lights, cells) float32 array at a time).
_CELLS_PER_BATCH = 256


def build_light_grid(positions, reach, lo, hi, cells=LIGHT_GRID_CELLS) -> LightGrid | None:
    """The grid over the box [lo, hi] of lights at `positions` (n, 3) with `reach` (n,): inf
    for a light that reaches everywhere (every cell lists it). None where no light has a
    finite reach (a list would hold every light) or the lists would exceed
    LIGHT_GRID_ENTRIES_MAX."""
    positions = np.asarray(positions, np.float64).reshape(-1, 3)
    reach = np.asarray(reach, np.float64)
    if not np.isfinite(reach).any():
        return None
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    pad = 1e-4 * float((hi - lo).max()) + 1e-6
    lo, hi = lo - pad, hi + pad
    side, dims = cube_cells(lo, hi, cells)
    widened = reach * (1.0 + GRID_REACH_MARGIN) + GRID_CELL_MARGIN * side
    limit = np.where(np.isfinite(reach), widened * widened, np.inf).astype(np.float32)
    gap_x, gap_y, gap_z = _axis_gaps(positions, lo, side, dims)
    count = int(dims.prod())
    cx, cy, cz = cell_coordinates(dims).T
    counts, entries, total = np.zeros(count, np.int64), [], 0
    for first in range(0, count, _CELLS_PER_BATCH):
        batch = slice(first, first + _CELLS_PER_BATCH)
        gap = gap_x[:, cx[batch]] + gap_y[:, cy[batch]] + gap_z[:, cz[batch]]
        # (cell, light) pairs in cell order, each cell's lights ascending: the lists' order.
        local, light = np.nonzero((gap <= limit[:, None]).T)
        counts[batch] = np.bincount(local, minlength=gap.shape[1])
        total += len(light)
        if total > LIGHT_GRID_ENTRIES_MAX:
            return None
        entries.append(light)
    return LightGrid(
        origin=lo,
        cell=float(side),
        dims=tuple(int(d) for d in dims),
        first=np.cumsum(counts) - counts,
        counts=counts,
        entries=np.concatenate(entries),
    )


def cell_of(grid: LightGrid, points) -> np.ndarray:
    """Each point's cell index, -1 outside the box (lights_data.glsl light_grid_range)."""
    xyz = np.floor((np.asarray(points, np.float64) - grid.origin) / grid.cell).astype(np.int64)
    dims = np.array(grid.dims)
    inside = np.all((xyz >= 0) & (xyz < dims), axis=1)
    index = xyz[:, 0] + dims[0] * (xyz[:, 1] + dims[1] * xyz[:, 2])
    return np.where(inside, index, -1)
