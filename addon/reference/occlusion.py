"""Float64 twins of shaders/lighting/occlusion.glsl: GTAO's slice visibility, the sky maps'
direction weight and the specular occlusion, vectorised; `slice_visibility_integral` is the
integral the first closes, `sky_visibility` the weighted mean the sky maps' pass takes."""

import numpy as np


def gtao_slice_visibility(h1, h2, n) -> np.ndarray:
    h1, h2, n = (np.asarray(a, np.float64) for a in (h1, h2, n))
    cos_n, sin_n = np.cos(n), np.sin(n)
    return 0.25 * (-np.cos(2.0 * h1 - n) + cos_n + 2.0 * h1 * sin_n) + 0.25 * (
        -np.cos(2.0 * h2 - n) + cos_n + 2.0 * h2 * sin_n
    )


def slice_visibility_integral(h1, h2, n, steps=20000) -> np.ndarray:
    """The integral over theta in [h1, h2] of cos(theta - n) |sin theta| (the slice's
    cosine-weighted solid angle; an open slice about n = 0 gives 1), by the midpoint rule:
    the ground truth of gtao_slice_visibility."""
    h1, h2, n = np.broadcast_arrays(*(np.asarray(a, np.float64) for a in (h1, h2, n)))
    t = (np.arange(steps) + 0.5) / steps
    theta = h1[..., None] + (h2 - h1)[..., None] * t
    f = np.cos(theta - n[..., None]) * np.abs(np.sin(theta))
    return f.mean(axis=-1) * (h2 - h1)


def specular_occlusion(NoV, ao, roughness) -> np.ndarray:
    NoV, ao, roughness = (np.asarray(a, np.float64) for a in (NoV, ao, roughness))
    base = np.clip(NoV, 0.0, 1.0) + np.clip(ao, 0.0, 1.0)
    return np.clip(base ** np.exp2(-16.0 * roughness - 1.0) - 1.0 + ao, 0.0, 1.0)


def sky_direction_weight(N, towards_sky, share) -> np.ndarray:
    N, d = np.asarray(N, np.float64), np.asarray(towards_sky, np.float64)
    return np.asarray(share, np.float64) * np.maximum(np.sum(N * d, axis=-1), 0.0)


def sky_visibility(N, directions, shares, lit) -> np.ndarray:
    """(points,) the world light's visibility at normals N (points, 3) from each direction's
    lit fraction `lit` (points, directions): the mean weighted by sky_direction_weight, 1
    where no direction is above the surface (as sky_occlusion_frag.glsl)."""
    w = sky_direction_weight(N[:, None, :], directions[None], shares[None])
    total = w.sum(axis=1)
    seen = (w * lit).sum(axis=1)
    return np.where(total > 0.0, np.clip(seen / np.where(total > 0.0, total, 1.0), 0.0, 1.0), 1.0)
