"""The sun's map covers every receiver point the camera sees (map_plan._sun_layer)."""

import math
from types import SimpleNamespace

import numpy as np

from lucent.core.shadows.map_plan import _sun_layers, look_at, perspective


def _euler_z_axis(x, y, z):
    """-Z of Blender's XYZ Euler rotation: a sun's direction of travel."""
    cx, sx, cy, sy, cz, sz = (
        math.cos(x),
        math.sin(x),
        math.cos(y),
        math.sin(y),
        math.cos(z),
        math.sin(z),
    )
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return -(rz @ ry @ rx)[:, 2]


def test_a_sun_map_covers_the_seen_front_of_a_receiver_box():
    # Suzanne's box seen from (0, -4, 0.3), 1.5 rad down the X axis, under a slanted sun: the
    # corners were clamped into the box, which cut its front (the nose, chin, eye rims) away.
    eye = np.array([0.0, -4.0, 0.3])
    forward = np.array([0.0, math.sin(1.5), -math.cos(1.5)])
    view = look_at(eye, forward, (0, 0, 1))
    view_projection = perspective(math.radians(39.6), 0.1, 100.0) @ view
    lo, hi = np.array([-1.34, -0.83, -0.97]), np.array([1.34, 0.80, 0.95])
    box = lo + (hi - lo) * np.array([[(i >> k) & 1 for k in range(3)] for i in range(8)])
    light = SimpleNamespace(axis=_euler_z_axis(0.7, 0.2, 0.5))
    layers = _sun_layers(0, light, view_projection, box[None], box[None], 2048, view)
    assert len(layers) == 1
    points = lo + (hi - lo) * np.random.default_rng(1).random((20000, 3))
    clip = np.c_[points, np.ones(len(points))] @ view_projection.T
    seen = np.all(np.abs(clip[:, :3]) <= clip[:, 3:], axis=1)
    assert seen.mean() > 0.9
    ndc = np.c_[points[seen], np.ones(seen.sum())] @ layers[0].view_projection.T
    assert np.all(np.abs(ndc[:, :3] / ndc[:, 3:]) <= 1.0)
