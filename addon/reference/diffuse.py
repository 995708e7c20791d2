"""Float64 twins of shaders/diffuse.glsl: BRDF * cos(theta_i) per unit albedo.

Vectors are (..., 3) arrays (unit or zero, as the GLSL expects), scalars broadcast against
the leading axes. Same branches and guards as the GLSL (parsed from guards.glsl).
"""

import numpy as np

from .guards import DEFINES, PI, safe_normalize

POW_MIN_BASE = float(DEFINES["LUCENT_POW_MIN_BASE"])
ON_MIN_COS = float(DEFINES["LUCENT_ON_MIN_COS"])
MINNAERT_MIN_NOV = float(DEFINES["LUCENT_MINNAERT_MIN_NOV"])


def diffuse_lambert(NoL) -> np.ndarray:
    """Twin of diffuse_lambert(float NoL): max(NoL, 0) / pi."""
    return np.maximum(np.asarray(NoL, dtype=np.float64), 0.0) / PI


def oren_nayar_ab(sigma):
    """Oren & Nayar 1994 qualitative model: (A, B) for roughness sigma (radians, the standard
    deviation of the facet slope angle). A = 1 - 0.5 s^2/(s^2 + 0.33), B = 0.45 s^2/(s^2 + 0.09)
    (the thesis prints 0.99 for 0.09: a misprint). sigma = 0 gives exactly (1, 0), Lambert.
    Scalars in, Python floats out; arrays in, float64 arrays out."""
    if np.ndim(sigma) == 0:
        s2 = float(sigma) * float(sigma)
        return 1.0 - 0.5 * s2 / (s2 + 0.33), 0.45 * s2 / (s2 + 0.09)
    s2 = np.square(np.asarray(sigma, dtype=np.float64))
    return 1.0 - 0.5 * s2 / (s2 + 0.33), 0.45 * s2 / (s2 + 0.09)


def _dot(a, b) -> np.ndarray:
    return np.sum(a * b, axis=-1)


def _f64(*arrays):
    return [np.asarray(a, dtype=np.float64) for a in arrays]


def diffuse_oren_nayar(N, L, V, A, B) -> np.ndarray:
    """Twin of diffuse_oren_nayar(vec3 N, vec3 L, vec3 V, float A, float B)."""
    N, L, V, A, B = _f64(N, L, V, A, B)
    NoL = _dot(N, L)
    NoV = _dot(N, V)
    lit = (NoL > 0.0) & (NoV > 0.0)
    sin_i = np.linalg.norm(np.cross(N, L), axis=-1)
    sin_r = np.linalg.norm(np.cross(N, V), axis=-1)
    light_lower = NoL < NoV
    sin_alpha = np.where(light_lower, sin_i, sin_r)
    sin_beta = np.where(light_lower, sin_r, sin_i)
    cos_beta = np.maximum(NoL, NoV)
    tan_beta = sin_beta / np.maximum(cos_beta, ON_MIN_COS)
    L_t = safe_normalize(L - N * NoL[..., None])
    V_t = safe_normalize(V - N * NoV[..., None])
    cos_c = np.maximum(_dot(L_t, V_t), 0.0)
    out = diffuse_lambert(NoL) * (A + B * cos_c * sin_alpha * tan_beta)
    return np.where(lit, out, 0.0)


def diffuse_minnaert(NoL, NoV, m) -> np.ndarray:
    """Twin of diffuse_minnaert(float NoL, float NoV, float m): (N.L)^m (N.V)^(m-1) / pi."""
    NoL, NoV, m = _f64(NoL, NoV, m)
    lit = (NoL > 0.0) & (NoV > 0.0)
    k = np.maximum(m, 0.0) - 1.0
    nov = np.where(k < 0.0, np.maximum(NoV, MINNAERT_MIN_NOV), NoV)
    base = np.maximum(NoL * nov, POW_MIN_BASE)
    with np.errstate(all="ignore"):  # unlit points only; masked below
        darkening = np.where(k == 0.0, 1.0, np.power(base, k))
    return np.where(lit, diffuse_lambert(NoL) * darkening, 0.0)
