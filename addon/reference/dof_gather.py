"""Float64 twin of shaders/post/dof_gather_frag.glsl: depth of field gathered from the frame
drawn through the lens's centre (its colour and camera depth), in a background and a
foreground layer. Images are (height, width, ...) rows bottom-up, as the GPU's."""

import math

import numpy as np

from .bloom import around_3x3
from .guards import PI, load_defines

MIN_COC = float(load_defines("post/dof_coc.glsl")["LUCENT_DOF_MIN_COC"])


def coc(z, coc_scale, focus, orthographic, max_radius):
    """The signed circle of confusion in pixels (behind the focus > 0), clamped."""
    z = np.asarray(z, np.float64)
    c = coc_scale * (z / focus - 1.0) if orthographic else coc_scale * (1.0 / focus - 1.0 / z)
    return np.clip(c, -max_radius, max_radius)


def shape_distance(v, blades, rotation, ratio):
    """|v| in units of the aperture's shape (a disc, or the polygon of `blades` corners turned
    by `rotation`, x squeezed by `ratio`)."""
    v = np.array(v, np.float64)
    v[..., 0] *= ratio
    r = np.linalg.norm(v, axis=-1)
    if blades < 3:
        return r
    sector = 2.0 * PI / blades
    # Cycles' regular_polygon_sample: corners at rotation + (2k + 1) pi / blades.
    a = np.mod(np.arctan2(v[..., 1], v[..., 0]) - rotation + 0.5 * sector, sector) - 0.5 * sector
    return np.where(r == 0.0, 0.0, r * np.cos(a) / math.cos(0.5 * sector))


def near_depth(depth):
    """The nearest of each pixel's 3 x 3 depths (clamped to the frame)."""
    return np.min(around_3x3(np.asarray(depth, np.float64)), axis=0)


def coc_tiles(depth, params, tile):
    """The largest |circle of confusion| (at least MIN_COC) of each tile, then of each tile's
    3 x 3 neighbours: the reach of the circles that can cover a pixel of the tile."""
    coc_scale, focus, ortho, largest = params
    c = np.abs(coc(depth, coc_scale, focus, ortho > 0.5, largest))
    h, w = c.shape
    th, tw = -(-h // tile), -(-w // tile)
    padded = np.full((th * tile, tw * tile), MIN_COC)
    padded[:h, :w] = np.maximum(c, MIN_COC)
    tiles = padded.reshape(th, tile, tw, tile).max(axis=(1, 3))
    return np.max(around_3x3(tiles), axis=0)


def gather(color, depth, pattern, params, shape):
    """The gathered image from the colour and the camera depth at the pixel centres. pattern:
    (points, 2) on the unit shape; params = (coc_scale, focus, orthographic, the largest
    circle allowed, also the tiles' size); shape = (blades, rotation, ratio)."""
    color, depth = np.asarray(color, np.float64), near_depth(depth)
    coc_scale, focus, ortho, largest = params
    h, w = depth.shape
    rows, cols = np.arange(h), np.arange(w)
    tile = int(largest)

    def cocs(z):
        return np.maximum(np.abs(coc(z, coc_scale, focus, ortho > 0.5, largest)), MIN_COC)

    def at(k, radius):
        """Pattern point k at `radius` (per pixel) around each pixel: the pixel it lands on
        and the rounded offset's reach in units of the shape."""
        dx = np.floor(pattern[k, 0] * radius + 0.5)
        dy = np.floor(pattern[k, 1] * radius + 0.5)
        qr = np.clip(rows[:, None] + dy.astype(int), 0, h - 1)
        qc = np.clip(cols[None, :] + dx.astype(int), 0, w - 1)
        return qr, qc, shape_distance(np.stack([dx, dy], axis=-1), *shape)

    pattern = np.asarray(pattern, np.float64)
    reach_here = coc_tiles(depth, params, tile)[(rows // tile)[:, None], (cols // tile)[None, :]]
    cp = cocs(depth)
    wp = 1.0 / cp**2
    background = color * wp[..., None]
    background_weight = wp.copy()
    foreground = np.zeros_like(color)
    foreground_weight = np.zeros((h, w))
    opacity = np.zeros((h, w))
    area = PI * reach_here**2 / len(pattern)
    for k in range(len(pattern)):
        qr, qc, reach = at(k, reach_here)
        zq = depth[qr, qc]
        cq = cocs(zq)
        behind = zq >= depth
        wb = np.where(behind & (reach <= np.minimum(cq, cp)), 1.0 / cq**2, 0.0)
        background += color[qr, qc] * wb[..., None]
        background_weight += wb
        wf = np.where(~behind & (reach <= cq), 1.0 / cq**2, 0.0)
        foreground += color[qr, qc] * wf[..., None]
        foreground_weight += wf
        opacity += area * wf / PI
    back = background / background_weight[..., None]
    safe = np.where(foreground_weight > 0.0, foreground_weight, 1.0)
    front = np.where((foreground_weight > 0.0)[..., None], foreground / safe[..., None], back)
    alpha = np.clip(opacity, 0.0, 1.0)[..., None]
    return back + (front - back) * alpha
