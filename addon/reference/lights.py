"""Float64 twins of shaders/lights.glsl: spot_attenuation and light_sample.

Same branches and guards as the GLSL, vectorised: every argument broadcasts against the others
over the leading (point) axes; `kind` may differ per point. The light kind codes are parsed
from lights.glsl's `#define LIGHT_*` so the twin cannot disagree with the shader about them.
"""

from typing import NamedTuple

import numpy as np

from .guards import MIN_DIST_SQ, MIN_LEN_SQ, load_defines, safe_normalize

KINDS = load_defines("lights.glsl", prefix="LIGHT_")
LIGHT_POINT = KINDS["LIGHT_POINT"]
LIGHT_SUN = KINDS["LIGHT_SUN"]
LIGHT_SPOT = KINDS["LIGHT_SPOT"]
LIGHT_AREA = KINDS["LIGHT_AREA"]


class LightSample(NamedTuple):
    L: np.ndarray  # (..., 3) unit direction to the light, or 0 at the light itself
    irradiance: np.ndarray  # (..., 3) at normal incidence


def _dot(a, b) -> np.ndarray:
    return np.sum(a * b, axis=-1)


def spot_attenuation(local, cos_half, spot_smooth) -> np.ndarray:
    """Twin of spot_attenuation(vec3 local, float cos_half, float spot_smooth) -> (...)."""
    local = np.asarray(local, dtype=np.float64)
    cos_half = np.asarray(cos_half, dtype=np.float64)
    spot_smooth = np.asarray(spot_smooth, dtype=np.float64)
    cos_angle = -local[..., 2] / np.sqrt(np.maximum(_dot(local, local), MIN_LEN_SQ))
    inside = cos_angle > cos_half
    t = cos_angle - cos_half
    blending = (t < spot_smooth) & (spot_smooth > 0.0)
    s = t / np.where(spot_smooth > 0.0, spot_smooth, 1.0)
    smooth = s * s * (3.0 - 2.0 * s)
    return np.where(inside, np.where(blending, smooth, 1.0), 0.0)


def light_sample(
    kind, light_pos, axis, soft_radius_sq, intensity, shape, spot_frame, P
) -> LightSample:
    """Twin of light_sample(); `shape` is (..., >=2) (cos_half, spot_smooth, ...) and
    `spot_frame` (..., 3, 3) with the rows of the GLSL mat3 (spot_frame * v = rows . v)."""
    kind = np.asarray(kind)
    light_pos = np.asarray(light_pos, dtype=np.float64)
    axis = np.asarray(axis, dtype=np.float64)
    soft_radius_sq = np.asarray(soft_radius_sq, dtype=np.float64)
    intensity = np.asarray(intensity, dtype=np.float64)
    shape = np.asarray(shape, dtype=np.float64)
    spot_frame = np.asarray(spot_frame, dtype=np.float64)
    P = np.asarray(P, dtype=np.float64)

    d = light_pos - P
    dist_sq = np.maximum(_dot(d, d) + soft_radius_sq, MIN_DIST_SQ)
    L = safe_normalize(d)
    falloff = 1.0 / dist_sq
    local = np.einsum("...ij,...j->...i", spot_frame, -d)
    spot = spot_attenuation(local, shape[..., 0], shape[..., 1])
    area = np.maximum(_dot(axis, -L), 0.0)
    falloff = np.where(
        kind == LIGHT_SPOT, falloff * spot, np.where(kind == LIGHT_AREA, falloff * area, falloff)
    )
    sun = (kind == LIGHT_SUN)[..., None]
    L = np.where(sun, -axis, L)
    irradiance = np.where(sun, intensity, intensity * falloff[..., None])
    return LightSample(L, irradiance)
