"""Float64 twins of shaders/shadow_math.glsl: cube_face, shadow_offset_point,
shadow_tan_theta, shadow_depth_bias, pcss_penumbra and shadow_pass_value, with the same guards (vectorised over leading axes).
LUCENT_SHADOW_MAX_TAN is parsed from the GLSL so the twin cannot drift from the shader.
"""

import numpy as np

from .guards import DEFINES, MIN_DIST_SQ, MIN_LEN_SQ, load_defines

MAX_TAN = load_defines("shadow_math.glsl", prefix="LUCENT_SHADOW_")["LUCENT_SHADOW_MAX_TAN"]


def _dot(a, b):
    return np.sum(np.asarray(a, np.float64) * np.asarray(b, np.float64), axis=-1)


def cube_face(d) -> np.ndarray:
    """0..5 for +X, -X, +Y, -Y, +Z, -Z by the major axis (ties: x before y before z)."""
    d = np.asarray(d, np.float64)
    a = np.abs(d)
    x_major = (a[..., 0] >= a[..., 1]) & (a[..., 0] >= a[..., 2])
    y_major = ~x_major & (a[..., 1] >= a[..., 2])
    face = np.where(d[..., 2] > 0.0, 4, 5)
    face = np.where(y_major, np.where(d[..., 1] > 0.0, 2, 3), face)
    return np.where(x_major, np.where(d[..., 0] > 0.0, 0, 1), face)


def _angles(N, L):
    NoL = np.clip(np.abs(_dot(N, L)), 0.0, 1.0)
    sin_theta = np.sqrt(np.maximum(1.0 - NoL * NoL, 0.0))
    return NoL, sin_theta


def shadow_offset_point(P, N, L, texel, normal_offset) -> np.ndarray:
    N = np.asarray(N, np.float64)
    _, sin_theta = _angles(N, L)
    towards = np.where((_dot(N, L) >= 0.0)[..., None], N, -N)
    amount = np.asarray(normal_offset, np.float64) * np.asarray(texel, np.float64) * sin_theta
    return np.asarray(P, np.float64) + towards * amount[..., None]


def shadow_tan_theta(N, L) -> np.ndarray:
    NoL, sin_theta = _angles(N, L)
    return np.minimum(sin_theta / np.maximum(NoL, MIN_LEN_SQ), MAX_TAN)


def shadow_depth_bias(N, L, texel, bias_constant, bias_slope) -> np.ndarray:
    return np.asarray(texel, np.float64) * (bias_constant + bias_slope * shadow_tan_theta(N, L))


def pcss_penumbra(receiver, blocker, light_radius, perspective) -> np.ndarray:
    gap = np.maximum(np.asarray(receiver, np.float64) - blocker, 0.0)
    return np.where(
        perspective,
        gap * light_radius / np.maximum(blocker, MIN_DIST_SQ),
        gap * light_radius,
    )


PASS_MIN_LIGHT = float(DEFINES["LUCENT_PASS_MIN_LIGHT"])


def shadow_pass_value(lit, unshadowed) -> np.ndarray:
    """The Shadow pass (EEVEE's): `lit` / `unshadowed` per channel (..., 3), 0 in a channel no
    light reaches (below LUCENT_PASS_MIN_LIGHT), averaged over the three."""
    lit = np.asarray(lit, np.float64)
    unshadowed = np.asarray(unshadowed, np.float64)
    reached = unshadowed > PASS_MIN_LIGHT
    through = lit / np.maximum(unshadowed, PASS_MIN_LIGHT)
    return np.where(reached, through, 0.0).mean(axis=-1)
