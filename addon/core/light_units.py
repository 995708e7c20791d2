"""Blender's light units converted to radiometric quantities the shaders use.

Blender defines light power as the power an ideal emitter of that type radiates
(measured against Cycles in docs/ACCURACY.md):
- point and spot: P watts radiated uniformly over the sphere, so intensity I = P / (4 pi) W/sr;
  a spot only masks that sphere with its cone, it does not concentrate it.
- sun: strength S is the irradiance in W/m^2 on a surface facing it.
- area: a one-sided Lambertian emitter of power P has radiance P / (pi A) and on-axis
  intensity P / pi, falling off as cos(theta) (Lucent treats it as a point at its centre).
The light's `exposure` scales by 2^exposure, and Cycles then divides radiance by pi once more
for the diffuse BRDF, which the shaders do (diffuse.glsl).
"""

import math

import numpy as np


def radiometric_intensity(kind: str, color, power: float, exposure: float = 0.0) -> np.ndarray:
    scale = power * (2.0**exposure)
    if kind in ("POINT", "SPOT"):
        scale /= 4.0 * math.pi
    elif kind == "AREA":
        scale /= math.pi
    elif kind != "SUN":
        raise ValueError(f"unknown light type {kind!r}")
    return np.asarray(color[:3], dtype=np.float64) * scale


def spot_cone(spot_size: float, spot_blend: float) -> tuple[float, float]:
    """(cos of the half angle, smoothstep width in cosine) as Cycles derives them."""
    cos_half = math.cos(0.5 * spot_size)
    return cos_half, (1.0 - cos_half) * spot_blend
