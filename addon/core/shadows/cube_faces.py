"""A point light's six cube faces: the order the shaders pick them in (shadow_math.glsl
cube_face, by the major axis) and each face's view axes, which the shader projects a point
with instead of a matrix a face (shadows.glsl light_shadow)."""

import numpy as np

# (forward, up) in world space: +X, -X, +Y, -Y, +Z, -Z.
CUBE_FACES = (
    ((1, 0, 0), (0, -1, 0)),
    ((-1, 0, 0), (0, -1, 0)),
    ((0, 1, 0), (0, 0, 1)),
    ((0, -1, 0), (0, 0, -1)),
    ((0, 0, 1), (0, -1, 0)),
    ((0, 0, -1), (0, -1, 0)),
)


def _axes(forward, up):
    """(right, up, forward) of map_plan.look_at's view: its rows are right, up and -forward."""
    f = np.asarray(forward, dtype=np.float64)
    right = np.cross(f, up)
    right /= np.linalg.norm(right)
    return right, np.cross(right, f), f


CUBE_AXES = tuple(_axes(forward, up) for forward, up in CUBE_FACES)
