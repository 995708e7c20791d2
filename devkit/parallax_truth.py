"""Parallax occlusion mapping's ground truth in float64 (issue 10, point 4; thesis 7.1.5,
Tatarchuk 2006): where a view ray meets a height field over a flat surface, with Blender's semantics (the surface displaced
outward by (Height - Midlevel) x Scale along its normal, so relief rises above the mesh where
Height > Midlevel and sinks below it elsewhere).

Tangent space: the surface is z = 0, uv in [0, 1) spans `size` world units on each axis, the
height image (rows bottom-up, wrapped) is read bilinearly. A ray comes in along -V (V towards
the eye, V.z > 0) through the base point uv0, and meets the displaced surface where its height
above z = 0 equals h(uv). `exact_hit` marches densely and bisects (the ground truth);
the real-time search is lucent.reference.parallax.pom_hit, the shader's twin.
"""

import numpy as np

from lucent.reference.parallax import bilinear, ray_point, relief_range


def smooth_height(texels=256) -> np.ndarray:
    """A smooth height image in [0, 1], `texels` squared: a few waves of different directions
    and lengths (the unit tests' and scripts/parallax_report.py's)."""
    y, x = np.mgrid[0:texels, 0:texels] / texels
    f = (
        np.sin(2 * np.pi * (3 * x + y))
        + 0.6 * np.sin(2 * np.pi * (5 * y - 2 * x) + 1.0)
        + 0.3 * np.sin(2 * np.pi * (9 * x + 7 * y) + 2.0)
    )
    return (f - f.min()) / (f.max() - f.min())


def exact_hit(height, uv0, V, midlevel, scale, size, steps=4096, bisections=40) -> np.ndarray:
    """(n, 2) the uv where each ray first meets the displaced surface: a dense march from the
    relief's top to its bottom, then bisection of the crossing."""
    V = np.asarray(V, np.float64)
    lo, hi = relief_range(height, midlevel, scale)
    cos = V[:, 2]
    t0, t1 = -hi / cos, -lo / cos  # the ray's height -t cos runs from hi to lo
    s = np.linspace(0.0, 1.0, steps + 1)
    t = t0[:, None] + (t1 - t0)[:, None] * s[None]
    uv, ray_h = ray_point(uv0, V, size, t)
    n = len(uv0)
    surf = bilinear(height, uv.reshape(-1, 2)).reshape(n, -1)
    below = ray_h <= (surf - midlevel) * scale
    first = np.argmax(below, axis=1)  # 0 where the ray starts below (it never does: t0 = top)
    a, b = t[np.arange(n), np.maximum(first - 1, 0)], t[np.arange(n), first]
    for _ in range(bisections):
        m = 0.5 * (a + b)
        uv_m, h_m = ray_point(uv0, V, size, m[:, None])
        under = h_m[:, 0] <= (bilinear(height, uv_m[:, 0]) - midlevel) * scale
        a, b = np.where(under, a, m), np.where(under, m, b)
    return ray_point(uv0, V, size, (0.5 * (a + b))[:, None])[0][:, 0]
