"""Float64 twins of shaders/specular.glsl.

Same branches, guards (parsed from guards.glsl) and return conventions as the GLSL: the
thesis lobes (Phong, Blinn-Phong, Schlick) carry no cosine factor, the Ward and normalised
forms are BRDF * cos(theta_i) per unit specular albedo (see the header of specular.glsl).
Vectors are (..., 3) arrays, scalars broadcast against the leading axes.
"""

import numpy as np

from .guards import DEFINES, PI, safe_normalize

POW_MIN_BASE = float(DEFINES["LUCENT_POW_MIN_BASE"])
WARD_MIN_NOL_NOV = float(DEFINES["LUCENT_WARD_MIN_NOL_NOV"])
WARD_MIN_NOH_SQ = float(DEFINES["LUCENT_WARD_MIN_NOH_SQ"])
MIN_ROUGHNESS = float(DEFINES["LUCENT_MIN_ROUGHNESS"])


def _dot(a, b) -> np.ndarray:
    return np.sum(a * b, axis=-1)


def _f64(*arrays):
    return [np.asarray(a, dtype=np.float64) for a in arrays]


def reflect(incident, normal) -> np.ndarray:
    """GLSL reflect(I, N) = I - 2 dot(N, I) N."""
    return incident - 2.0 * _dot(normal, incident)[..., None] * normal


def half_vector(L, V) -> np.ndarray:
    """Twin of half_vector(vec3 L, vec3 V): safe_normalize(L + V)."""
    L, V = _f64(L, V)
    return safe_normalize(L + V)


def specular_lobe_pow(x, e) -> np.ndarray:
    """Twin of specular_lobe_pow(float x, float e): 0 where x <= 0, else clamp(x)^max(e, 0)."""
    x, e = _f64(x, e)
    base = np.clip(x, POW_MIN_BASE, 1.0)
    return np.where(x > 0.0, np.power(base, np.maximum(e, 0.0)), 0.0)


def anisotropy_frame(N, direction):
    """Twin of anisotropy_frame(vec3 N, vec3 direction, out vec3 T, out vec3 B) -> (T, B)."""
    N, direction = _f64(N, direction)
    T = safe_normalize(np.cross(N, direction))
    return T, np.cross(N, T)


def _facing(N, L, V):
    NoL = _dot(N, L)
    NoV = _dot(N, V)
    return NoL, NoV, (NoL > 0.0) & (NoV > 0.0)


def specular_phong(N, L, V, n) -> np.ndarray:
    """Twin of specular_phong: (R.V)^n, R = reflect(-L, N); no cosine factor."""
    N, L, V, n = _f64(N, L, V, n)
    _, _, lit = _facing(N, L, V)
    R = reflect(-L, N)
    return np.where(lit, specular_lobe_pow(_dot(R, V), n), 0.0)


def specular_blinn_phong(N, H, n) -> np.ndarray:
    """Twin of specular_blinn_phong: (N.H)^n with H normalised; no cosine factor, no gating."""
    N, H, n = _f64(N, H, n)
    return specular_lobe_pow(_dot(N, safe_normalize(H)), n)


def specular_schlick(N, L, V, n) -> np.ndarray:
    """Twin of specular_schlick: t / (n (1 - t) + t), t = R.V clamped to [0, 1]."""
    N, L, V, n = _f64(N, L, V, n)
    _, _, lit = _facing(N, L, V)
    t = np.minimum(_dot(reflect(-L, N), V), 1.0)
    e = np.maximum(n, 0.0)
    ok = lit & (t > 0.0)
    t_safe = np.where(ok, t, 1.0)
    return np.where(ok, t_safe / (e * (1.0 - t_safe) + t_safe), 0.0)


def ward_normalization(NoL, NoV, ax, ay) -> np.ndarray:
    """Twin of ward_normalization: N.L / (4 pi ax ay sqrt(max(N.L N.V, floor)))."""
    NoL, NoV, ax, ay = _f64(NoL, NoV, ax, ay)
    return NoL / np.sqrt(np.maximum(NoL * NoV, WARD_MIN_NOL_NOV)) / (4.0 * PI * ax * ay)


def _ward_setup(N, L, V):
    NoL, NoV, lit = _facing(N, L, V)
    H = half_vector(L, V)
    NoH = _dot(N, H)
    return NoL, NoV, H, NoH, lit & (NoH > 0.0)


def specular_ward_iso(N, L, V, sigma) -> np.ndarray:
    """Twin of specular_ward_iso: exp(-tan^2 th / s^2) / (4 pi s^2 sqrt(N.L N.V)) * N.L."""
    N, L, V, sigma = _f64(N, L, V, sigma)
    NoL, NoV, H, NoH, ok = _ward_setup(N, L, V)
    NxH = np.cross(N, H)
    tan2 = _dot(NxH, NxH) / np.maximum(NoH * NoH, WARD_MIN_NOH_SQ)
    s = np.maximum(sigma, MIN_ROUGHNESS)
    out = np.exp(-tan2 / (s * s)) * ward_normalization(NoL, NoV, s, s)
    return np.where(ok, out, 0.0)


def _ward_aniso(N, L, V, T, B, sx, sy, fast):
    N, L, V, T, B, sx, sy = _f64(N, L, V, T, B, sx, sy)
    NoL, NoV, H, NoH, ok = _ward_setup(N, L, V)
    ax = np.maximum(sx, MIN_ROUGHNESS)
    ay = np.maximum(sy, MIN_ROUGHNESS)
    hx = _dot(H, T) / ax
    hy = _dot(H, B) / ay
    if fast:
        exponent = 2.0 * (hx * hx + hy * hy) / (1.0 + NoH)
    else:
        exponent = (hx * hx + hy * hy) / np.maximum(NoH * NoH, WARD_MIN_NOH_SQ)
    with np.errstate(invalid="ignore"):  # 1 + NoH = 0 only where masked
        out = np.exp(-exponent) * ward_normalization(NoL, NoV, ax, ay)
    return np.where(ok, out, 0.0)


def specular_ward_aniso(N, L, V, T, B, sx, sy) -> np.ndarray:
    """Twin of specular_ward_aniso (exact exponent -((H.T/sx)^2 + (H.B/sy)^2) / (H.N)^2)."""
    return _ward_aniso(N, L, V, T, B, sx, sy, fast=False)


def specular_ward_aniso_fast(N, L, V, T, B, sx, sy) -> np.ndarray:
    """Twin of specular_ward_aniso_fast (the thesis's exponent -2 (...) / (1 + H.N))."""
    return _ward_aniso(N, L, V, T, B, sx, sy, fast=True)


def specular_phong_normalized(N, L, V, n) -> np.ndarray:
    """Twin of specular_phong_normalized: (n+2)/(2 pi) (R.V)^n max(N.L, 0)."""
    N, L, V, n = _f64(N, L, V, n)
    e = np.maximum(n, 0.0)
    return specular_phong(N, L, V, e) * ((e + 2.0) / (2.0 * PI)) * np.maximum(_dot(N, L), 0.0)


def specular_blinn_phong_normalized(N, H, L, n) -> np.ndarray:
    """Twin of specular_blinn_phong_normalized:
    (n+2)(n+4) / (8 pi (2^(-n/2) + n)) (N.H)^n max(N.L, 0)."""
    N, H, L, n = _f64(N, H, L, n)
    NoL = _dot(N, L)
    e = np.maximum(n, 0.0)
    norm = (e + 2.0) * (e + 4.0) / (8.0 * PI * (np.exp2(-0.5 * e) + e))
    out = specular_blinn_phong(N, H, e) * norm * NoL
    return np.where(NoL > 0.0, out, 0.0)
