"""Exact 2-D shadow outlines for the shadow tests: convex hulls and point-in-polygon with the
distance to the outline (NumPy only)."""

import numpy as np


def convex_hull(points) -> np.ndarray:
    """Andrew's monotone chain: the hull's vertices counter-clockwise, (H, 2)."""
    pts = sorted(map(tuple, np.asarray(points, float)))
    if len(pts) < 3:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def inside_and_distance(polygon, xy):
    """Inside a convex CCW polygon, and the distance to its boundary, for (P, 2) points."""
    a, b = polygon, np.roll(polygon, -1, axis=0)
    e = b - a
    rel = xy[:, None, :] - a[None]
    inside = np.all(e[None, :, 0] * rel[..., 1] - e[None, :, 1] * rel[..., 0] >= 0, axis=1)
    t = np.clip(np.einsum("pej,ej->pe", rel, e) / np.einsum("ej,ej->e", e, e), 0.0, 1.0)
    closest = a[None] + t[..., None] * e[None]
    return inside, np.linalg.norm(xy[:, None, :] - closest, axis=2).min(axis=1)


def analytic_sun_shadow(vertices, direction, size, extent):
    """Pixel-centre mask of the shadow a convex caster throws on z = 0 along `direction`, and
    each pixel's distance to its outline in px (orthographic top view of `extent` m)."""
    t = -vertices[:, 2] / direction[2]
    ground = vertices[:, :2] + t[:, None] * direction[None, :2]
    hull = convex_hull(ground)
    centres = (np.arange(size) + 0.5) / size * extent - extent / 2
    x, y = np.meshgrid(centres, -centres)  # image rows go down, world y up
    inside, distance = inside_and_distance(hull, np.stack([x.ravel(), y.ravel()], axis=1))
    return inside.reshape(size, size), distance.reshape(size, size) * size / extent
