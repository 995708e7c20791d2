"""Float64 twin of shaders/post/dof_gather_frag.glsl: depth of field gathered from the frame
drawn through the lens's centre (its colour and camera depth), in a background and a
foreground layer. Images are (height, width, ...) rows bottom-up, as the GPU's."""

import math

import numpy as np

from .guards import PI, load_defines

MIN_COC = float(load_defines("post/dof_gather_frag.glsl")["LUCENT_DOF_MIN_COC"])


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


def gather(color, depth, pattern, params, shape):
    """The gathered image. pattern: (points, 2) offsets in the unit shape; params = (coc_scale,
    focus, orthographic, max_radius); shape = (blades, rotation, ratio)."""
    color, depth = np.asarray(color, np.float64), np.asarray(depth, np.float64)
    coc_scale, focus, ortho, max_radius = params
    h, w = depth.shape

    def cocs(z):
        return np.maximum(np.abs(coc(z, coc_scale, focus, ortho > 0.5, max_radius)), MIN_COC)

    cp = cocs(depth)
    wp = 1.0 / cp**2
    background = color * wp[..., None]
    background_weight = wp.copy()
    foreground = np.zeros_like(color)
    foreground_weight = np.zeros((h, w))
    opacity = np.zeros((h, w))
    area = PI * max_radius**2 / len(pattern)
    rows, cols = np.arange(h), np.arange(w)
    for o in np.asarray(pattern, np.float64) * max_radius:
        # GLSL's round() of an exact half may go either way; the twin rounds half away from 0.
        dx, dy = (int(np.sign(c) * np.floor(abs(c) + 0.5)) for c in o)
        qr, qc = np.clip(rows + dy, 0, h - 1), np.clip(cols + dx, 0, w - 1)
        zq = depth[qr[:, None], qc[None, :]]
        cq = cocs(zq)
        step = np.stack(
            np.broadcast_arrays((qc - cols)[None, :], (qr - rows)[:, None]), axis=-1
        ).astype(np.float64)
        reach = shape_distance(step, *shape)
        cq_color = color[qr[:, None], qc[None, :]]
        behind = zq >= depth
        wb = np.where(behind & (reach <= np.minimum(cq, cp)), 1.0 / cq**2, 0.0)
        background += cq_color * wb[..., None]
        background_weight += wb
        wf = np.where(~behind & (reach <= cq), 1.0 / cq**2, 0.0)
        foreground += cq_color * wf[..., None]
        foreground_weight += wf
        opacity += area * wf / PI
    back = background / background_weight[..., None]
    safe = np.where(foreground_weight > 0.0, foreground_weight, 1.0)
    front = np.where((foreground_weight > 0.0)[..., None], foreground / safe[..., None], back)
    alpha = np.clip(opacity, 0.0, 1.0)[..., None]
    return back + (front - back) * alpha
