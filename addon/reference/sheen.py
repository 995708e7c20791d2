"""Float64 twin of shaders/lighting/sheen.glsl: the Principled BSDF's sheen layer as Cycles
evaluates it (intern/cycles/kernel/closure/bsdf_sheen.h): the microfiber sheen of Zeltner,
Burley and Chiang, "Practical Multiple-Scattering Sheen Using Linearly Transformed Cosines"
(SIGGRAPH 2022), a linearly transformed cosine (LTC) fitted to a volumetric fibre layer.

Cycles reads the LTC's two coefficients and the layer's albedo from a 32 x 32 table over
(view cosine, roughness). Lucent evaluates the paper's rational fits of the same three
quantities instead (no table to ship; the fits' error against Cycles is measured in
docs/MATERIALS.md). Conventions as in principled.py: unit N, L, V; f * cos(N, L) returned.
"""

import numpy as np

from .guards import PI, load_defines
from .lights import orthonormal_frame

# The guards, read from sheen.glsl (explained there): Cycles' roughness floor (the fits'
# albedo Gaussian narrows as roughness -> 0) and the LTC scale / albedo below which Cycles
# drops the closure.
_GUARDS = load_defines("sheen.glsl", prefix="LUCENT_SHEEN_")
SHEEN_MIN_ROUGHNESS = _GUARDS["LUCENT_SHEEN_MIN_ROUGHNESS"]
SHEEN_MIN_VALUE = _GUARDS["LUCENT_SHEEN_MIN_VALUE"]


def sheen_ltc(mu, roughness):
    """(a, b, albedo) of the sheen LTC at view cosine mu: the inverse transform
    [[a, 0, b], [0, a, 0], [0, 0, 1]] in the frame whose x axis points towards V."""
    x = np.clip(np.asarray(mu, np.float64), 0.0, 1.0)
    y = np.clip(np.asarray(roughness, np.float64), SHEEN_MIN_ROUGHNESS, 1.0)
    a = (2.58126 * x + 0.813703 * y) * y / (1.0 + 0.310327 * x * x + 2.60994 * x * y)
    b = (
        np.sqrt(1.0 - x)
        * (y - 1.0)
        * y**3
        / (0.0000254053 + 1.71228 * x - 1.71506 * x * y + 1.34174 * y * y)
    )
    s = y * (0.0206607 + 1.58491 * y) / (0.0379424 + y * (1.32227 + y))
    m = y * (-0.193854 + y * (-1.14885 + y * (1.7932 - 0.95943 * y * y))) / (0.046391 + y)
    o = y * (0.000654023 + (-0.0207818 + 0.119681 * y) * y) / (1.26264 + y * (-1.92021 + y))
    albedo = np.exp(-0.5 * ((x - m) / s) ** 2) / (s * np.sqrt(2.0 * PI)) + o
    albedo = np.clip(albedo, 0.0, 1.0)
    empty = (np.abs(a) < SHEEN_MIN_VALUE) | (albedo < SHEEN_MIN_VALUE)
    return a, b, np.where(empty, 0.0, albedo)


def sheen_frame(N, V):
    """Cycles' make_orthonormals_safe_tangent(N, V): T towards V in the tangent plane,
    B = N x V normalised; any frame when V is along N (the lobe is then symmetric)."""
    N, V = np.asarray(N, np.float64), np.asarray(V, np.float64)
    B = np.cross(N, V)
    length = np.linalg.norm(B, axis=-1, keepdims=True)
    fallback = orthonormal_frame(N)[0]
    B = np.where(length * length > 1e-18, B / np.maximum(length, 1e-300), fallback)
    return np.cross(B, N), B


def sheen_lobe(N, T, B, L, a, b):
    """The normalised LTC (f * cos per unit albedo) towards L in the frame (T, B, N)."""
    N, L = np.asarray(N, np.float64), np.asarray(L, np.float64)
    x, y, z = (np.sum(L * axis, axis=-1) for axis in (T, B, N))
    len_sq = (a * x + b * z) ** 2 + (a * y) ** 2 + z * z
    value = z / PI * (a / np.maximum(len_sq, 1e-300)) ** 2
    return np.where(z > 0.0, value, 0.0)
