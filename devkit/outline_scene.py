"""Outlines against analytic lines (issue 11, point 5): a UV sphere and a turned cube under an
orthographic camera looking along +y (6 m across 96 px), so each line's place on the screen is
exact: the sphere's silhouette a circle, the cube's visible edges its projected segments
(silhouette where one of an edge's faces turns away, crease where both face the camera)."""

import math

import numpy as np
from mathutils import Euler

from .builders import add_camera, add_cube, add_light, add_sphere, diffuse_material, empty_scene

SIZE = (96, 64)
ORTHO_SCALE = 6.0  # metres across the frame's width
SPHERE = ((-1.2, 0.0, 0.0), 1.0)
CUBE = ((1.3, 0.0, 0.0), 1.4, (0.5, 0.3, 0.6))  # centre, size, Euler XYZ


def build(width=1.5):
    scene = empty_scene(*SIZE)
    add_sphere(
        radius=SPHERE[1],
        segments=64,
        rings=32,
        location=SPHERE[0],
        material=diffuse_material(),
        smooth=True,
    )
    add_cube(size=CUBE[1], location=CUBE[0], rotation=CUBE[2], material=diffuse_material("Cube"))
    add_light("SUN", energy=3.0, rotation=(0.5, 0.2, 0.3))
    add_camera(location=(0, -10, 0), rotation=(math.radians(90), 0, 0), ortho_scale=ORTHO_SCALE)
    scene.lucent.aa_samples = 1
    scene.lucent.outline = True
    scene.lucent.outline_width = width
    scene.lucent.outline_color = (1.0, 0.0, 0.0)
    return scene


def to_pixels(points):
    """World (x, z) of the view along +y to pixel coordinates (x right, y up, rows bottom-up)."""
    points = np.asarray(points, np.float64)
    px_per_m = SIZE[0] / ORTHO_SCALE
    return np.stack(
        [points[..., 0] * px_per_m + SIZE[0] / 2, points[..., 2] * px_per_m + SIZE[1] / 2], -1
    )


def cube_edges():
    """[(a, b, kind)] in pixels: the cube's visible edges, kind 'silhouette' or 'crease'."""
    centre, size, rotation = CUBE
    R = np.array(Euler(rotation, "XYZ").to_matrix())
    corners = {c: np.asarray(centre) + R @ (0.5 * size * np.array(c)) for c in _signs()}
    out = []
    for a in _signs():
        for axis in range(3):
            if a[axis] > 0:
                continue
            b = tuple(-v if k == axis else v for k, v in enumerate(a))
            # The two faces meeting at edge a-b: the other two axes' sides.
            others = [k for k in range(3) if k != axis]
            facing = [(R @ (np.eye(3)[k] * a[k]))[1] < 0.0 for k in others]  # toward -y
            if any(facing):
                kind = "crease" if all(facing) else "silhouette"
                out.append((*to_pixels([corners[a], corners[b]]), kind))
    return out


def _signs():
    return [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]


def distance_to_segments(segments, shape):
    """(h, w) distance from each pixel centre to the nearest of the segments [(a, b)]."""
    h, w = shape
    p = np.stack(np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5), -1)
    best = np.full(shape, np.inf)
    for a, b in segments:
        ab = b - a
        t = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(p - (a + t[..., None] * ab), axis=-1))
    return best
