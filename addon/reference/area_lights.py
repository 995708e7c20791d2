"""Float64 twins of shaders/lighting/area_lights.glsl, and the exact integrals they stand for.

An area light is a one-sided Lambertian emitter of radiance L_e (light_units.py: P / (pi A)).
Its irradiance at P with normal N is L_e times the projected solid angle of the part of it
above P's horizon, which for a polygon is Lambert's edge sum (Arvo 1995, "Applications of
Irradiance Tensors"): with v_i the vertices relative to P, in order, the vector irradiance
Phi = 1/2 sum_i theta_i (v_i x v_i+1) / |v_i x v_i+1|, theta_i the angle between v_i and
v_i+1, and E = L_e Phi . N once the polygon is clipped to the horizon (N . v >= 0). A disk or
an ellipse is a polygon of AREA_ELLIPSE_EDGES edges scaled to the ellipse's area; its error
against the exact integral is measured in blend_tests/unit/test_reference_area_lights.py.
Beyond FAR_RATIO diagonals, wholly above the horizon, it is Lambert's point (the edge sum
cancels in float32 there).

`exact_irradiance` integrates the same emitter by a dense midpoint rule over its surface,
independently of the edge sum: the ground truth the twin is held to.
"""

import numpy as np

from .guards import load_defines

_DEFINES = load_defines("area_lights.glsl", prefix="LUCENT_AREA")
ELLIPSE_EDGES = _DEFINES["LUCENT_AREA_ELLIPSE_EDGES"]
FAR_RATIO = _DEFINES["LUCENT_AREA_FAR_RATIO"]
# The regular polygon's area is (n / 2) sin(2 pi / n) of the unit circle's pi: its radius is
# scaled so that the areas (and so the far-field irradiance) agree.
ELLIPSE_SCALE = float(np.sqrt(np.pi / (0.5 * ELLIPSE_EDGES * np.sin(2.0 * np.pi / ELLIPSE_EDGES))))


def _dot(a, b):
    return np.sum(a * b, axis=-1)


def polygon_offsets(ellipse: bool) -> np.ndarray:
    """(n, 2) vertex offsets in units of the half extents, counter-clockwise about +z (the
    light's back; it shines along -z), as area_light_vertex."""
    if not ellipse:
        return np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])
    phi = 2.0 * np.pi * (np.arange(ELLIPSE_EDGES) + 0.5) / ELLIPSE_EDGES
    return ELLIPSE_SCALE * np.stack([np.cos(phi), np.sin(phi)], -1)


def edge_vector(a, e) -> np.ndarray:
    """Twin of area_edge: theta (a x b) / |a x b| for b = a + e, from the edge vector e so
    that a far, small light's cross product does not cancel; 0 for a degenerate edge."""
    c = np.cross(a, e)
    s = np.linalg.norm(c, axis=-1)
    theta = np.arctan2(s, _dot(a, a + e))
    ratio = np.where(s > 0.0, theta / np.where(s > 0.0, s, 1.0), 0.0)
    return c * ratio[..., None]


class _ClippedPolygon:
    """The horizon-clipped polygon's edge sum, vertex by vertex, per point: `add(point, mask)`
    appends `point` (relative to the light's centre, as the shader's AreaPolygon) where
    `mask` holds."""

    def __init__(self, rel, shape):
        self.rel = rel
        self.total = np.zeros(shape)
        self.first = np.zeros(shape)
        self.previous = np.zeros(shape)
        self.started = np.zeros(shape[:-1], bool)

    def add(self, point, mask):
        edge = edge_vector(self.rel + self.previous, point - self.previous)
        self.total += np.where((mask & self.started)[..., None], edge, 0.0)
        self.first = np.where((mask & ~self.started)[..., None], point, self.first)
        self.previous = np.where(mask[..., None], point, self.previous)
        self.started |= mask

    def closed(self):
        edge = edge_vector(self.rel + self.previous, self.first - self.previous)
        return self.total + np.where(self.started[..., None], edge, 0.0)


def vector_irradiance(P, N, center, half_x, half_y, ellipse) -> np.ndarray:
    """Twin of area_vector_irradiance: Phi (..., 3) per unit radiance of the light clipped to
    P's horizon (E = L_e Phi . N); 0 where P is behind or in the light's plane."""
    P, N, center, half_x, half_y = (
        np.asarray(a, np.float64) for a in (P, N, center, half_x, half_y)
    )
    offsets = polygon_offsets(ellipse)
    rel = center - P
    axis = np.cross(half_y, half_x)  # the direction the light shines (-z local)
    front = _dot(-rel, axis) > 0.0
    shape = np.broadcast_shapes(P.shape, N.shape, center.shape, half_x.shape, half_y.shape)
    polygon = _ClippedPolygon(np.broadcast_to(rel, shape), shape)
    height = _dot(rel, N)
    dist_sq = _dot(rel, rel)
    span = np.abs(_dot(half_x, N)) + np.abs(_dot(half_y, N))
    diagonal_sq = 4.0 * (_dot(half_x, half_x) + _dot(half_y, half_y))
    far = (height >= span) & (dist_sq > FAR_RATIO * FAR_RATIO * diagonal_sq)
    shape_area = np.pi if ellipse else 4.0
    safe_sq = np.where(dist_sq > 0.0, dist_sq, 1.0)  # at the centre: behind (front is False)
    point = rel * (shape_area * _dot(-rel, axis) / (safe_sq * safe_sq))[..., None]
    n = len(offsets)
    for k in range(n):
        # Sutherland-Hodgman against the horizon: each vertex above it, then the crossing.
        a = np.broadcast_to(offsets[k, 0] * half_x + offsets[k, 1] * half_y, shape)
        b = offsets[(k + 1) % n, 0] * half_x + offsets[(k + 1) % n, 1] * half_y
        ha, hb = height + _dot(a, N), height + _dot(b, N)
        crossing = (ha >= 0.0) != (hb >= 0.0)
        t = np.where(crossing, ha / np.where(crossing, ha - hb, 1.0), 0.0)
        polygon.add(a, np.broadcast_to(ha >= 0.0, shape[:-1]))
        polygon.add(a + (b - a) * t[..., None], np.broadcast_to(crossing, shape[:-1]))
    edge_sum = np.where(far[..., None], point, 0.5 * polygon.closed())
    return np.where(front[..., None], edge_sum, 0.0)


def light_area(half_x, half_y, ellipse) -> np.ndarray:
    """The emitter's area: 4 |x| |y| for a rectangle, pi |x| |y| for an ellipse."""
    size = np.linalg.norm(half_x, axis=-1) * np.linalg.norm(half_y, axis=-1)
    return size * (np.pi if ellipse else 4.0)


def exact_irradiance(P, N, center, half_x, half_y, ellipse, steps=600) -> np.ndarray:
    """E / L_e at each P by a midpoint rule over the emitter itself (steps^2 cells of its
    bounding rectangle, the ellipse's by inclusion of the cell centre), float64:
    sum of cos(N, w) cos(axis, -w) / d^2 dA over the part above the horizon."""
    P, N = np.atleast_2d(P).astype(np.float64), np.atleast_2d(N).astype(np.float64)
    center, half_x, half_y = (np.asarray(a, np.float64) for a in (center, half_x, half_y))
    s = (np.arange(steps) + 0.5) / steps * 2.0 - 1.0
    u, v = np.meshgrid(s, s, indexing="ij")
    u, v = u.ravel(), v.ravel()
    keep = (u * u + v * v <= 1.0) if ellipse else np.ones_like(u, bool)
    if ellipse:
        # The disc's cells are weighted so their total area is exactly pi |x| |y|.
        cell = light_area(half_x, half_y, True) / keep.sum()
    else:
        cell = light_area(half_x, half_y, False) / len(u)
    points = center + u[keep, None] * half_x + v[keep, None] * half_y
    axis = np.cross(half_y, half_x)
    axis = axis / np.linalg.norm(axis)
    out = np.empty(len(P))
    for i in range(len(P)):  # per query point: each a vectorised sum over the emitter
        w = points - P[i]
        d2 = _dot(w, w)
        cos_r = np.maximum(_dot(w, N[i]), 0.0) / np.sqrt(d2)
        cos_l = np.maximum(_dot(-w, axis), 0.0) / np.sqrt(d2)
        out[i] = np.sum(cos_r * cos_l / d2) * cell
    return out
