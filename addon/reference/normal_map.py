"""Float64 twin of shaders/surface/normal_map.glsl: Blender's tangent-space Normal Map node."""

import numpy as np

from .guards import safe_normalize


def normal_map_tangent(N, T, sign, color, strength) -> np.ndarray:
    N, T, color = (np.asarray(a, np.float64) for a in (N, T, color))
    sign = np.asarray(sign, np.float64)[..., None]
    strength = np.asarray(strength, np.float64)[..., None]
    c = color * 2.0 - 1.0
    cx, cy = c[..., :1] * strength, c[..., 1:2] * strength
    t = np.clip(strength, 0.0, 1.0)
    cz = 1.0 * (1.0 - t) + c[..., 2:3] * t
    B = sign * np.cross(N, T)
    return safe_normalize(cx * T + cy * B + cz * N)


# The Normal Map node's spaces: the colour's vector is flipped in y and z for Blender's own
# object and world spaces (Cycles' "strange blender convention"), read through the object's
# normal matrix for the object spaces.
NORMAL_MAP_FLIP = {
    "OBJECT": (1.0, 1.0, 1.0),
    "WORLD": (1.0, 1.0, 1.0),
    "BLENDER_OBJECT": (1.0, -1.0, -1.0),
    "BLENDER_WORLD": (1.0, -1.0, -1.0),
}
OBJECT_SPACES = ("OBJECT", "BLENDER_OBJECT")


def normal_map_object(N, to_world, flip, color, strength, backfacing) -> np.ndarray:
    """Twin of normal_map_object (Cycles' svm_node_normal_map outside tangent space)."""
    N, color = np.asarray(N, np.float64), np.asarray(color, np.float64)
    c = (color * 2.0 - 1.0) * np.asarray(flip, np.float64)
    mapped = safe_normalize(np.einsum("ij,...j->...i", np.asarray(to_world, np.float64), c))
    mapped = np.where(np.asarray(backfacing)[..., None], -mapped, mapped)
    strength = np.asarray(strength, np.float64)[..., None]
    blended = safe_normalize(N + (mapped - N) * np.maximum(strength, 0.0))
    mapped = np.where(strength != 1.0, blended, mapped)
    return np.where(np.sum(mapped * mapped, axis=-1, keepdims=True) > 0.0, mapped, N)


def bump_shadowing_term(Ns, N, L, diffuse) -> np.ndarray:
    """Twin of bump_shadowing_term (Cycles' bsdf.h, Conty Estevez et al. 2019)."""
    Ns, N, L = (np.asarray(a, np.float64) for a in (Ns, N, L))
    cos_ns_l, cos_ns_n, cos_n_l = (np.sum(a * b, axis=-1) for a, b in ((Ns, L), (Ns, N), (N, L)))
    cos_i, cos_d = np.abs(cos_ns_l), np.abs(cos_ns_n)
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha2 = np.clip(0.125 * (1.0 / (cos_d * cos_d) - 1.0), 0.0, 1.0)
        lam = 0.5 * (np.sqrt(1.0 + alpha2 * (1.0 / (cos_i * cos_i) - 1.0)) - 1.0)
        smooth = 1.0 / (1.0 + lam)
    diffuse = np.broadcast_to(np.asarray(diffuse, bool), cos_i.shape)
    out = np.where(
        (~diffuse) | (cos_d >= 1.0) | (cos_i >= 1.0), 1.0, np.where(cos_i < 1e-6, 0.0, smooth)
    )
    return np.where(cos_ns_l * cos_ns_n * cos_n_l < 0.0, 0.0, out)


def bump_normal(N, dPdx, dPdy, dhdx, dhdy, strength, distance) -> np.ndarray:
    """Twin of bump_normal (Cycles' svm_node_set_bump)."""
    N, dPdx, dPdy = (np.asarray(a, np.float64) for a in (N, dPdx, dPdy))
    dhdx, dhdy = (np.asarray(a, np.float64)[..., None] for a in (dhdx, dhdy))
    Rx, Ry = np.cross(dPdy, N), np.cross(N, dPdx)
    det = np.sum(dPdx * Rx, axis=-1, keepdims=True)
    surfgrad = dhdx * Rx + dhdy * Ry
    sign_det = np.where(det < 0.0, -1.0, 1.0)
    n = safe_normalize(np.abs(det) * N - distance * sign_det * surfgrad)
    s = max(float(strength), 0.0)
    mixed = s * n + (1.0 - s) * N
    mixed = mixed / np.linalg.norm(mixed, axis=-1, keepdims=True)
    return np.where(np.sum(n * n, axis=-1, keepdims=True) == 0.0, N, mixed)
