"""Float64 twin of shaders/lighting/environment_bump.glsl: EMBM's dU/dV lookup, and the
angular error of its direction against the per-pixel mirror direction it stands for."""

import numpy as np

from .world_light import direction_to_equirectangular, equirectangular_to_direction


def embm_dudv_uv(R, slope, scale) -> np.ndarray:
    return direction_to_equirectangular(R) + np.asarray(scale, np.float64)[..., None] * np.asarray(
        slope, np.float64
    )


def embm_angular_error(R_exact, R_smooth, slope, scale) -> np.ndarray:
    """Radians between the direction EMBM reads (its coordinates' direction) and R_exact."""
    uv = embm_dudv_uv(R_smooth, slope, scale)
    d = equirectangular_to_direction(uv[..., 0], uv[..., 1])
    cos = np.clip(np.sum(d * np.asarray(R_exact, np.float64), axis=-1), -1.0, 1.0)
    return np.arccos(cos)
