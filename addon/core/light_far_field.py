"""The far field of culled lights: what the light threshold cuts off each light (past its
reach, and the part its window fades) is not dropped but summed at the nodes (cell corners) of a coarse
grid's nodes as an ambient cube (Valve's: the irradiance of the six axis directions), read
back trilinearly (shaders/lighting/lights_data.glsl light_far_field) and lit as diffuse light
along the normal. Without it, a floor under 1024 dim lights lost 65 % of its light to
Blender's default threshold of 0.01 (scripts/light_scaling.py).

Per node, with E_l light l's culled irradiance (its channels' mean) and L_l the unit
direction to it: the six sums E(+-k) = sum_l E_l max(+-L_l.k, 0), S = sum_l E_l and the culled
irradiance per channel (rgb). A surface of normal N gets rgb / S * sum_k N_k^2 E(sign(N_k) k):
exact for the six axis normals. Each light is its centre, as lights.glsl light_sample: its
soft radius, spot cone and an area light's cosine. Pure NumPy, matrix products over (cells,
lights) blocks.
"""

from dataclasses import dataclass

import numpy as np

from ..reference.guards import MIN_DIST_SQ
from ..reference.lights import spot_attenuation
from .light_grid import cell_coordinates, cube_cells
from .limits import FAR_FIELD_CELLS

FAR_FIELD_TEXELS = 3  # (E+x, E-x, E+y, E-y), (E+z, E-z, S, 0), (rgb, 0) per node
# Nodes summed together against every light (a (cells, lights) float64 block at a time).
_NODES_PER_BATCH = 512


@dataclass(frozen=True)
class FarField:
    origin: np.ndarray  # (3,) the box's lowest corner
    cell: float
    dims: tuple  # nodes along x, y, z (x fastest): its cells + 1
    texels: np.ndarray  # (nodes, FAR_FIELD_TEXELS, 4) float32


def grid_nodes(origin, cell, dims) -> np.ndarray:
    """(nodes, 3): `dims` nodes per axis `cell` apart from `origin`, x fastest. Nodes, not
    cell centres, so the box's faces (a floor at its bottom) are sampled where they are."""
    return np.asarray(origin) + cell * cell_coordinates(dims)


def far_field(lights, reach_sq, culled, lo, hi, cells=FAR_FIELD_CELLS) -> FarField | None:
    """The far field over the box [lo, hi] of the lights marked `culled` (those with a reach
    from the threshold), each times 1 - its window (lights_data.glsl light_reach_window) at
    the grid's nodes; None where none is culled."""
    chosen = np.flatnonzero(culled)
    if not len(chosen):
        return None
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    side, cells_per_axis = cube_cells(lo, hi, cells)
    dims = tuple(int(d) + 1 for d in cells_per_axis)  # nodes
    nodes = grid_nodes(lo, side, dims)
    sel = [lights[i] for i in chosen]
    p = np.array([light.position for light in sel])
    intensity = np.array([light.intensity for light in sel])
    mean = intensity.mean(axis=1)
    soft = np.array([light.soft_radius_sq for light in sel])
    r2 = np.asarray(reach_sq, np.float64)[chosen]
    spots = np.flatnonzero([light.kind == "SPOT" for light in sel])
    areas = np.flatnonzero([light.kind == "AREA" for light in sel])
    frames = np.array([sel[i].spot_frame for i in spots]).reshape(-1, 3, 3)
    cones = np.array([(sel[i].spot_cos_half, sel[i].spot_smooth) for i in spots]).reshape(-1, 2)
    axes = np.array([sel[i].axis for i in areas]).reshape(-1, 3)
    out = np.zeros((len(nodes), FAR_FIELD_TEXELS, 4))
    p_sq = (p * p).sum(axis=1)
    for first in range(0, len(nodes), _NODES_PER_BATCH):
        c = nodes[first : first + _NODES_PER_BATCH]
        d_sq = np.maximum(p_sq[None] + (c * c).sum(axis=1)[:, None] - 2.0 * c @ p.T, 0.0)
        falloff = 1.0 / np.maximum(d_sq + soft[None], MIN_DIST_SQ)
        distance = np.sqrt(np.maximum(d_sq, 1e-30))
        if len(spots):  # the cone at each node: the spot's frame times (node - light)
            local = np.einsum("lij,clj->cli", frames, c[:, None, :] - p[spots][None])
            falloff[:, spots] *= spot_attenuation(local, cones[:, 0], cones[:, 1])
        if len(areas):  # a one-sided Lambertian emitter: cos of the angle off its axis
            toward = (c @ axes.T - (axes * p[areas]).sum(axis=1)[None]) / distance[:, areas]
            falloff[:, areas] *= np.maximum(toward, 0.0)
        window = np.clip(r2[None] / np.maximum(d_sq, MIN_DIST_SQ) - 1.0, 0.0, 1.0)
        culled_part = falloff * (1.0 - window)  # (cells, lights): irradiance per unit I
        energy = culled_part * mean[None]  # E_l
        block = out[first : first + _NODES_PER_BATCH]
        for k in range(3):  # E(+-k): the lights on each side of the axis
            along = (p[None, :, k] - c[:, k, None]) / distance  # L_l . k
            texel, first_sum = k // 2, (2 * k) % 4  # x, y in texel 0; z in texel 1
            block[:, texel, first_sum] = (energy * np.maximum(along, 0.0)).sum(axis=1)
            block[:, texel, first_sum + 1] = (energy * np.maximum(-along, 0.0)).sum(axis=1)
        block[:, 1, 2] = energy.sum(axis=1)
        block[:, 2, :3] = culled_part @ intensity
    return FarField(lo, float(side), dims, out.astype(np.float32))
