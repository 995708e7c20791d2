"""Frames with many lights: each light's reach, the light grid that culls them and the light
table the surface shaders read them from (shaders/lighting/lights_data.glsl). Pure NumPy.

Up to UNIFORM_LIGHTS_MAX lights a frame reads every light at every pixel from the light block
(exact, as Cycles). Past that each light reaches as far as it gives a white surface facing it
the light threshold (Blender's `scene.eevee.light_threshold`, as EEVEE), fading to nothing
over its last stretch (lights_data.glsl light_window), and the grid lists, per cell of a box
around what the frame draws, the lights that reach into it. A light's Custom Distance (EEVEE's
`use_custom_distance`) is its reach in any frame.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from .blocks import light_records, shadow_light_rows
from .light_far_field import FarField, far_field
from .light_grid import LightGrid, build_light_grid
from .limits import (
    LIGHT_RECORD_TEXELS,
    LIGHT_TABLE_WIDTH,
    MASK_LIGHTS_MAX,
    UNIFORM_LIGHTS_MAX,
)
from .shadows.map_plan import world_boxes

# The reach of a light that gives no light: not 0, which the records read as "everywhere".
NO_REACH = 1e-6


def uses_light_table(lights) -> bool:
    return len(lights) > UNIFORM_LIGHTS_MAX


def mask_slots(lights) -> int:
    """Screen-mask sampler slots a frame has: the light table takes the last one."""
    return MASK_LIGHTS_MAX - 1 if uses_light_table(lights) else MASK_LIGHTS_MAX


def light_reach(lights, threshold: float, thresholded: bool) -> np.ndarray:
    """(n,) each light's reach in metres, inf where it reaches everywhere: its Custom Distance,
    else (where `thresholded` and threshold > 0) the distance at which a white Lambertian
    surface facing it gets the radiance `threshold`, E / pi = I / (pi d^2) for its brightest
    channel (I: W/sr; an area light's near field is dimmer than I / d^2, so this is never
    shorter than its true reach); a sun reaches everywhere."""
    reach = np.full(len(lights), np.inf)
    for i, light in enumerate(lights):
        if light.kind == "SUN":
            continue
        if light.cutoff_distance > 0.0:
            reach[i] = light.cutoff_distance
        elif thresholded and threshold > 0.0:
            brightest = max(float(np.max(light.intensity)), 0.0)
            reach[i] = max(math.sqrt(brightest / (math.pi * threshold)), NO_REACH)
    return reach


def reach_sq(reach) -> np.ndarray:
    """The light records' intensity.w: reach^2, 0 for a light that reaches everywhere."""
    reach = np.asarray(reach, np.float64)
    return np.where(np.isfinite(reach), reach * reach, 0.0)


@dataclass
class LightPlan:
    """How a frame reads its lights (FramePlan.lights)."""

    table: bool = False  # past UNIFORM_LIGHTS_MAX: the light table, not the light block
    reach: np.ndarray = None  # (n,) metres, inf: everywhere
    # The table's grid (None: every light at every pixel); its lists cull only where
    # `lists` (Light Culling Grid): otherwise it holds only the far field.
    grid: LightGrid = None
    lists: bool = True
    warnings: list = field(default_factory=list)
    far: FarField = None  # what the threshold culls (None: nothing)


def plan_lights(lights, boxes, settings) -> LightPlan:
    """`boxes`: (m, 8, 3) world corners of what the frame draws (the grid's box)."""
    table = uses_light_table(lights)
    reach = light_reach(lights, settings.light_threshold, table)
    plan = LightPlan(table=table, reach=reach)
    plan.lists = settings.light_culling == "GRID"
    if table and len(boxes):
        corners = np.asarray(boxes).reshape(-1, 3)
        positions = np.array([light.position for light in lights])
        plan.grid = build_light_grid(positions, reach, corners.min(axis=0), corners.max(axis=0))
        thresholded = np.array([light.cutoff_distance <= 0.0 for light in lights]) & np.isfinite(
            reach
        )
        if plan.grid is not None and thresholded.any():
            lo, hi = plan.grid.origin, plan.grid.origin + plan.grid.cell * np.array(plan.grid.dims)
            plan.far = far_field(lights, reach_sq(reach), thresholded, lo, hi)
        if plan.grid is None and np.isfinite(reach).any():
            plan.warnings.append(
                f"{len(lights)} lights reach too far to be culled: each pixel reads every one "
                "(raise the Light Threshold)"
            )
    return plan


def cached_light_plan(snapshot, settings) -> LightPlan:
    """plan_lights over every instance's box (not only those the camera sees, so the grid
    holds while the view moves), once per snapshot and settings: the viewport keeps its
    snapshot over redraws until the depsgraph changes."""
    key = ("lights", settings.light_threshold, settings.light_culling)
    if key not in snapshot.derived:
        boxes = world_boxes(snapshot, range(len(snapshot.instances)))
        snapshot.derived[key] = plan_lights(snapshot.lights, boxes, settings)
    return snapshot.derived[key]


@dataclass(frozen=True)
class TableLayout:
    """Where the plan's grid and far field sit in the light table (LightBlock.grid_lists)."""

    plan: LightPlan
    cells_first: int  # the texel of the first cell's (first entry, count)
    lists_first: int  # the texel of the first four entries
    far_first: int = 0  # the texel of the far field's first node (0: none)


def pack_light_table(lights, plan: LightPlan, disc_samples) -> tuple:
    """((rows, LIGHT_TABLE_WIDTH, 4) float32 texels, TableLayout): each light's record (its
    shadow's two texels unset: write_shadow_rows), then the grid's cells, their far field,
    then the grid's lists four entries a texel, row by row."""
    n = len(lights)
    records = np.zeros((n, LIGHT_RECORD_TEXELS, 4), np.float32)
    light_part = light_records(lights, disc_samples, reach_sq(plan.reach))
    records[:, : light_part.shape[1]] = light_part
    parts = [records.reshape(-1, 4)]
    cells_first = lists_first = far_first = 0
    if plan.grid is not None:
        cells_first = n * LIGHT_RECORD_TEXELS
        cells = np.zeros((len(plan.grid.counts), 4), np.float32)
        cells[:, 0], cells[:, 1] = plan.grid.first, plan.grid.counts
        parts.append(cells)
        if plan.far is not None:
            far_first = cells_first + len(cells)
            parts.append(plan.far.texels.reshape(-1, 4))
        lists_first = sum(len(p) for p in parts)
        entries = np.zeros(4 * -(-len(plan.grid.entries) // 4), np.float32)
        entries[: len(plan.grid.entries)] = plan.grid.entries
        parts.append(entries.reshape(-1, 4))
    texels = np.concatenate(parts)
    rows = -(-len(texels) // LIGHT_TABLE_WIDTH)
    table = np.zeros((rows * LIGHT_TABLE_WIDTH, 4), np.float32)
    table[: len(texels)] = texels
    layout = TableLayout(plan, cells_first, lists_first, far_first)
    return table.reshape(rows, LIGHT_TABLE_WIDTH, 4), layout


def write_shadow_rows(texels, lights, shadows):
    """Each light's shadow (`shadows`: the frame's ShadowLayout or None) into its record's
    last two texels, in place: the rest of the table outlives the frame, these follow its
    camera (a sun's cascades)."""
    flat = texels.reshape(-1, 4)
    records = flat[: len(lights) * LIGHT_RECORD_TEXELS].reshape(len(lights), LIGHT_RECORD_TEXELS, 4)
    records[:, -2], records[:, -1] = shadow_light_rows(shadows, lights)


def cached_light_table(snapshot, plan: LightPlan, settings, disc_samples, shadows) -> tuple:
    """pack_light_table once per snapshot and settings, its shadow rows written each frame."""
    key = ("light_table", settings.light_threshold, settings.light_culling, disc_samples)
    if key not in snapshot.derived:
        snapshot.derived[key] = pack_light_table(snapshot.lights, plan, disc_samples)
    texels, layout = snapshot.derived[key]
    write_shadow_rows(texels, snapshot.lights, shadows)
    return texels, layout
