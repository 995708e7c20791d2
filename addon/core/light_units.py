"""Blender's light units converted to radiometric quantities the shaders use.

Blender defines light power as the power an ideal emitter of that type radiates
(measured against Cycles in docs/ACCURACY.md):
- point and spot: P watts radiated uniformly over the sphere, so intensity I = P / (4 pi) W/sr;
  a spot only masks that sphere with its cone, it does not concentrate it.
- sun: strength S is the irradiance in W/m^2 on a surface facing it.
- point and spot with a radius and soft falloff (the default): Cycles lights like a disc of
  that radius facing the point, irradiance I / (d^2 + r^2).
- spot cone: smoothstep over (cos a - cos(size/2)) / ((1 - cos(size/2)) * blend), no cos(a)
  factor, no normalisation; the angle is measured in the light's scaled local frame.
- area: a one-sided Lambertian emitter of power P has radiance P / (pi A) and on-axis
  intensity P / pi, falling off as cos(theta) (Lucent treats it as a point at its centre;
  docs/ACCURACY.md gives its error against Cycles' exact integral).
The light's `exposure` scales by 2^exposure, and Cycles then divides radiance by pi once more
for the diffuse BRDF, which the shaders do (diffuse.glsl).
"""

import math

import numpy as np


def radiometric_intensity(
    kind: str, color, power: float, exposure: float = 0.0, unnormalized_area: float = 1.0
) -> np.ndarray:
    """`unnormalized_area`: an area light with `normalize` off emits P / pi per m^2, so its
    intensity scales with its area; 1 otherwise."""
    scale = power * (2.0**exposure)
    if kind in ("POINT", "SPOT"):
        scale /= 4.0 * math.pi
    elif kind == "AREA":
        scale *= unnormalized_area / math.pi
    elif kind != "SUN":
        raise ValueError(f"unknown light type {kind!r}")
    return np.asarray(color[:3], dtype=np.float64) * scale


def spot_cone(spot_size: float, spot_blend: float) -> tuple[float, float]:
    """(cos of the half angle, smoothstep width in cosine) as Cycles derives them."""
    cos_half = math.cos(0.5 * spot_size)
    return cos_half, (1.0 - cos_half) * spot_blend
