"""Float64 twins of shaders/diffuse.glsl: BRDF * cos(theta_i) per unit albedo."""

import numpy as np

from .guards import PI


def diffuse_lambert(NoL) -> np.ndarray:
    """Twin of diffuse_lambert(float NoL): max(NoL, 0) / pi."""
    return np.maximum(np.asarray(NoL, dtype=np.float64), 0.0) / PI
