"""Float64 twin of the outlines (shaders/post/outline_frag.glsl): each surface pixel's line
coverage from the geometry buffer (octahedral view normal, depth, the object), searched over
the pixels within the line's reach. Images are (height, width, ...) rows bottom-up, as the
GPU's."""

import numpy as np

from .guards import load_defines, safe_normalize

MIN_FACING = float(load_defines("post/outline_frag.glsl")["LUCENT_OUTLINE_MIN_FACING"])
BACKGROUND_DEPTH = 1.0e10  # the geometry buffer's depth where no surface is


def octahedral_normal(e):
    """The unit normal of octahedral code `e` (..., 2) (surface_frag.glsl's encoding)."""
    e = np.asarray(e, np.float64)
    n = np.concatenate([e, (1.0 - np.abs(e[..., 0]) - np.abs(e[..., 1]))[..., None]], axis=-1)
    t = np.maximum(-n[..., 2], 0.0)
    for k in (0, 1):
        n[..., k] += np.where(n[..., k] >= 0.0, -t, t)
    return safe_normalize(n)


def rays(size, inverse_projection, orthographic):
    """(h, w, 3) per pixel: the view ray scaled to depth 1, or (orthographic) the point at z 0."""
    w, h = size
    x = (np.arange(w) + 0.5) / w * 2.0 - 1.0
    y = (np.arange(h) + 0.5) / h * 2.0 - 1.0
    ndc = np.stack(np.broadcast_arrays(x[None, :], y[:, None], -1.0, 1.0), axis=-1)
    a = ndc @ np.asarray(inverse_projection, np.float64).T
    near = a[..., :3] / a[..., 3:]
    if orthographic:
        near[..., 2] = 0.0
        return near
    return near / -near[..., 2:]


def points(ray, depth, orthographic):
    if orthographic:
        return np.concatenate([ray[..., :2], -depth[..., None]], axis=-1)
    return ray * depth[..., None]


def plane_depth(N, P, ray, orthographic):
    if orthographic:
        nz = N[..., 2]
        edge_on = np.abs(nz) < MIN_FACING
        slope = np.sum(N[..., :2] * (ray[..., :2] - P[..., :2]), axis=-1)
        return np.where(edge_on, -P[..., 2], -(P[..., 2] - slope / np.where(edge_on, 1.0, nz)))
    facing = np.sum(N * ray, axis=-1)
    edge_on = np.abs(facing) < MIN_FACING
    return np.where(edge_on, -P[..., 2], np.sum(N * P, -1) / np.where(edge_on, 1.0, facing))


def outline_mask(geometry, inverse_projection, options, orthographic):
    """Each pixel's line coverage (0 on the background) from the geometry buffer (h, w, 4);
    options: post_options.OutlineOptions."""
    geometry = np.asarray(geometry, np.float64)
    objects = geometry[..., 3]
    h, w = objects.shape
    ray = rays((w, h), inverse_projection, orthographic)
    N, depth = octahedral_normal(geometry[..., :2]), geometry[..., 2]
    P = points(ray, depth, orthographic)
    width = options.width
    reach = int(np.ceil(width + 1.0))
    cos_crease = np.cos(options.crease_angle)
    mask = np.zeros((h, w))
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            d = float(np.hypot(dx, dy))
            if d == 0.0 or d >= width + 1.0:
                continue
            rows, cols = np.arange(h) + dy, np.arange(w) + dx
            inside = ((rows >= 0) & (rows < h))[:, None] & ((cols >= 0) & (cols < w))[None, :]
            rows, cols = np.clip(rows, 0, h - 1), np.clip(cols, 0, w - 1)
            there = geometry[rows[:, None], cols[None, :]]
            other = there[..., 3]
            there_depth = there[..., 2]
            nearer = depth < there_depth
            line = np.zeros((h, w), bool)
            if options.objects:
                line |= (other != objects) & nearer
            if options.depth:
                expected = plane_depth(N, P, ray[rows[:, None], cols[None, :]], orthographic)
                off = np.abs(there_depth - expected) > options.depth_threshold * depth
                line |= ((other == objects) | (other < 0.0)) & nearer & off
            coverage = np.full((h, w), np.clip(width + 1.0 - d, 0.0, 1.0))
            if options.creases:
                there_n = octahedral_normal(there[..., :2])
                crease = ~line & (other == objects) & (np.sum(N * there_n, -1) < cos_crease)
                coverage = np.where(crease, np.clip(0.5 * width + 1.0 - d, 0.0, 1.0), coverage)
                line |= crease
            mask = np.where(line & inside, np.maximum(mask, coverage), mask)
    return np.where(objects < 0.0, 0.0, mask)
