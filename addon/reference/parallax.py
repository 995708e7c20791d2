"""Float64 twin of shaders/surface/parallax.glsl's search (issue 10; thesis 7.1.5, Tatarchuk
2006): where a view ray meets a height field over a flat surface, with Blender's semantics
(the surface displaced outward by (Height - Midlevel) x Scale along its normal, so relief
rises above the mesh where Height > Midlevel and sinks below it elsewhere).

Tangent space: the surface is z = 0, uv in [0, 1) spans `size` world units on each axis, the
height image (rows bottom-up, wrapped) is read bilinearly. A ray comes in along -V (V towards
the eye, V.z > 0) through the base point uv0, and meets the displaced surface where its height
above z = 0 equals h(uv). `pom_hit` is the shader's search: a linear march whose step count
follows the view angle, then secant steps between the last two samples (Risser 2007), with
the shader's own step counts; devkit/parallax_truth.py is the dense ground truth it is held
to.
"""

import numpy as np

from . import guards as _guards
from .guards import load_defines

_DEFINES = load_defines("parallax.glsl", prefix="LUCENT_PARALLAX_")
POM_MIN_STEPS = int(_DEFINES["LUCENT_PARALLAX_MIN_STEPS"])
POM_MAX_STEPS = int(_DEFINES["LUCENT_PARALLAX_MAX_STEPS"])
POM_SECANT_STEPS = int(_DEFINES["LUCENT_PARALLAX_SECANT_STEPS"])
SHADOW_STEPS = int(_DEFINES["LUCENT_PARALLAX_SHADOW_STEPS"])
MIN_COS = float(_DEFINES["LUCENT_PARALLAX_MIN_COS"])
SHADOW_SOFTNESS = float(_DEFINES["LUCENT_PARALLAX_SHADOW_SOFTNESS"])
MIN_SPREAD = float(_DEFINES["LUCENT_PARALLAX_MIN_SPREAD"])
MIN_LEN_SQ = _guards.MIN_LEN_SQ


def bilinear(height, uv) -> np.ndarray:
    """(n,) the height image (rows bottom-up, repeating) at uv (n, 2), texel centres at
    (i + 0.5) / size."""
    h, w = height.shape
    x = uv[:, 0] * w - 0.5
    y = uv[:, 1] * h - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = x - x0, y - y0
    x0, y0 = x0.astype(np.int64) % w, y0.astype(np.int64) % h
    x1, y1 = (x0 + 1) % w, (y0 + 1) % h
    top = height[y0, x0] * (1 - fx) + height[y0, x1] * fx
    bottom = height[y1, x0] * (1 - fx) + height[y1, x1] * fx
    return top * (1 - fy) + bottom * fy


def ray_point(uv0, V, size, t):
    """Points of the rays at parameter t (n,) or (n, k): (uv, height above the base)."""
    D = -V  # into the surface
    uv = uv0[..., None, :] + np.asarray(t)[..., None] * D[..., None, :2] / size
    return uv, np.asarray(t) * D[..., None, 2]


def relief_range(height, midlevel, scale):
    lo, hi = (float(height.min()) - midlevel) * scale, (float(height.max()) - midlevel) * scale
    return min(lo, hi), max(lo, hi)


def pom_steps(cos_view, min_steps=POM_MIN_STEPS, max_steps=POM_MAX_STEPS) -> np.ndarray:
    """The linear march's step count: max_steps at grazing views, min_steps head on (the
    shader's floor(mix(max, min, cos) + 0.5))."""
    c = np.clip(cos_view, 0.0, 1.0)
    return np.floor(max_steps + (min_steps - max_steps) * c + 0.5)


def pom_hit(
    height,
    uv0,
    V,
    midlevel,
    scale,
    size,
    min_steps=POM_MIN_STEPS,
    max_steps=POM_MAX_STEPS,
    secant_steps=POM_SECANT_STEPS,
    low_high=None,
) -> np.ndarray:
    """(n, 2) the real-time search's uv: pom_steps linear steps from the relief's top down to
    its bottom, the first sample under the surface and the one before it, then secant steps
    between them (each keeping the side of the crossing). `low_high`: the relief's range (the
    shader's LUCENT_PARALLAX_LOW / HIGH; default the image's own)."""
    V = np.asarray(V, np.float64)
    lo, hi = relief_range(height, midlevel, scale) if low_high is None else low_high
    if hi - lo <= 0.0:
        return np.array(uv0, np.float64)  # a flat field: the surface itself
    cos = np.maximum(V[:, 2], MIN_COS)
    t0, t1 = -hi / cos, -lo / cos
    count = pom_steps(V[:, 2], min_steps, max_steps)
    n = len(uv0)
    a, b = t0.copy(), t1.copy()  # the last sample above, the first below
    found = np.zeros(n, bool)
    for i in range(1, int(max_steps) + 1):
        active = (i <= count) & ~found
        t = t0 + (t1 - t0) * np.minimum(i / np.maximum(count, 1), 1.0)
        uv, ray_h = ray_point(uv0, V, size, t[:, None])
        under = ray_h[:, 0] <= (bilinear(height, uv[:, 0]) - midlevel) * scale
        hit = active & under
        b = np.where(hit, t, b)
        found |= hit
        a = np.where(active & ~under, t, a)

    def gap(t):  # the ray's height over the surface's: > 0 above
        uv, ray_h = ray_point(uv0, V, size, t[:, None])
        return ray_h[:, 0] - (bilinear(height, uv[:, 0]) - midlevel) * scale

    ga, gb = gap(a), gap(b)
    for _ in range(secant_steps):
        denom = ga - gb
        m = np.where(np.abs(denom) > 0.0, a + (b - a) * ga / np.where(denom != 0, denom, 1), a)
        gm = gap(m)
        above = gm > 0.0
        a, ga = np.where(above, m, a), np.where(above, gm, ga)
        b, gb = np.where(above, b, m), np.where(above, gb, gm)
    denom = ga - gb
    t = np.where(np.abs(denom) > 0.0, a + (b - a) * ga / np.where(denom != 0, denom, 1), a)
    return ray_point(uv0, V, size, t[:, None])[0][:, 0]


def disc_fraction_above(x) -> np.ndarray:
    """Twin of disc_fraction_above: the share of a unit disc above the line at height x."""
    c = np.clip(np.asarray(x, np.float64), -1.0, 1.0)
    return (np.arccos(c) - c * np.sqrt(np.maximum(1.0 - c * c, 0.0))) / np.pi


def _smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def relief_shadow(
    height,
    uv,
    hit_height,
    L,
    midlevel,
    scale,
    size,
    spread=0.0,
    soft=True,
    steps=SHADOW_STEPS,
    low_high=None,
) -> np.ndarray:
    """Twin of parallax_shadow: (n,) how much of a light along L (n, 3; tangent space, z the
    normal) reaches the relief's point at uv (n, 2), hit_height (n,) above the mesh; `spread`
    the tan of the light's angular radius (soft: the share of its disc above the horizon)."""
    L = np.asarray(L, np.float64)
    lo, hi = relief_range(height, midlevel, scale) if low_high is None else low_high
    cos_l = L[:, 2]
    rise = np.maximum(cos_l, MIN_COS)
    sin_l = np.sqrt(np.maximum(1.0 - rise * rise, 0.0))
    step = L[:, :2] / size  # the in-plane part of L per unit length, in uv
    spread = np.broadcast_to(np.asarray(spread, np.float64), rise.shape)
    disc = soft & (spread > MIN_SPREAD)
    climb = np.where(disc, np.maximum(rise - spread * sin_l, MIN_COS), rise)
    t_max = np.maximum(hi - hit_height, 0.0) / climb
    above = np.zeros(len(uv))
    horizon = np.full(len(uv), -1e30)
    for j in range(1, steps + 1):
        t = t_max * j / steps
        surface = (bilinear(height, uv + t[:, None] * step) - midlevel) * scale
        gap = surface - (hit_height + t * rise)
        above = np.maximum(above, gap)
        horizon = np.maximum(horizon, gap * sin_l / np.maximum(t + gap * rise, MIN_LEN_SQ))
    width = max(SHADOW_SOFTNESS * (hi - lo), MIN_LEN_SQ)
    hard = 1.0 - _smoothstep(0.0, width, above)
    lit = np.where(disc, disc_fraction_above(horizon / np.where(disc, spread, 1.0)), hard)
    return np.where(cos_l > 0.0, lit, 1.0)


def emboss_diffuse_scale(n_dot_l, height_here, height_shifted, footprint) -> np.ndarray:
    """Twin of parallax_emboss: the diffuse light's scale, (N.L + (h - h_shifted) / d) / N.L
    (N.L floored at MIN_COS in the quotient, the sum at 0), h_shifted the height d along the
    light's in-plane direction L - N (N.L)."""
    n_dot_l = np.asarray(n_dot_l, np.float64)
    slope = (np.asarray(height_here) - height_shifted) / np.maximum(footprint, MIN_LEN_SQ)
    return np.maximum(n_dot_l + slope, 0.0) / np.maximum(n_dot_l, MIN_COS)
