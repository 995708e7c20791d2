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


GOLDEN_ANGLE = load_defines("lights.glsl", prefix="LUCENT_GOLDEN")["LUCENT_GOLDEN_ANGLE"]


def orthonormal_frame(n):
    """Twin of orthonormal_frame (Duff et al. 2017)."""
    n = np.asarray(n, dtype=np.float64)
    sign_z = np.where(n[..., 2] >= 0.0, 1.0, -1.0)
    a = -1.0 / (sign_z + n[..., 2])
    b = n[..., 0] * n[..., 1] * a
    u = np.stack([1.0 + sign_z * n[..., 0] ** 2 * a, sign_z * b, -sign_z * n[..., 0]], -1)
    v = np.stack([b, sign_z + n[..., 1] ** 2 * a, -n[..., 1]], -1)
    return u, v


def light_disc_direction(kind, center, axis, radius, soft, P, k, count, jitter):
    """Twin of light_disc_direction: (direction, weight) of quadrature point k of `count` on
    a light's disc facing P (a sun's cone), in mirrored pairs (an odd count's last: the
    centre)."""
    center, axis, P = (np.asarray(a, dtype=np.float64) for a in (center, axis, P))
    radius, jitter = np.asarray(radius, np.float64), np.asarray(jitter, np.float64)
    pairs = count // 2
    j = k // 2
    paired = k < 2 * pairs
    t = np.where(paired, (j + jitter) / max(pairs, 1), 0.0)
    phi = j * GOLDEN_ANGLE + 2.0 * np.pi * jitter
    sign = -1.0 if k % 2 == 1 else 1.0
    dx, dy = sign * np.sqrt(t) * np.cos(phi), sign * np.sqrt(t) * np.sin(phi)
    sun = np.asarray(kind) == LIGHT_SUN
    u, v = orthonormal_frame(-axis)
    sun_dir = -axis + radius[..., None] * (dx[..., None] * u + dy[..., None] * v)
    sun_dir = sun_dir / np.linalg.norm(sun_dir, axis=-1, keepdims=True)
    d = center - P
    dist_sq = np.maximum(_dot(d, d), MIN_DIST_SQ)
    dist = np.sqrt(dist_sq)
    u, v = orthonormal_frame(d / dist[..., None])
    to_point = d + radius[..., None] * (dx[..., None] * u + dy[..., None] * v)
    point_sq = dist_sq + radius * radius * t
    soft_weight = dist * (dist_sq + radius * radius) / (count * point_sq * np.sqrt(point_sq))
    weight = np.where(sun | ~np.asarray(soft, bool), 1.0 / count, soft_weight)
    direction = np.where(sun[..., None], sun_dir, to_point / np.sqrt(point_sq)[..., None])
    return direction, weight


def light_reach_window(reach_sq, light_pos, P) -> np.ndarray:
    """Twin of lights_data.glsl light_reach_window: how much of a light reaches P (1 where reach_sq is
    0: it reaches everywhere)."""
    reach_sq = np.asarray(reach_sq, dtype=np.float64)
    d = np.asarray(light_pos, dtype=np.float64) - np.asarray(P, dtype=np.float64)
    window = np.clip(reach_sq / np.maximum(_dot(d, d), MIN_DIST_SQ) - 1.0, 0.0, 1.0)
    return np.where(reach_sq <= 0.0, 1.0, window)


def light_far_field(far, origin, cell, dims, P, N) -> np.ndarray:
    """Twin of lights_data.glsl light_far_field: the culled irradiance (..., 3) at P for the
    normal N, the ambient cube trilinear between the grid's nodes (far: (nodes, 3, 4), x
    fastest)."""
    dims = np.asarray(dims, dtype=np.float64)
    P = np.asarray(P, dtype=np.float64)
    N = np.broadcast_to(np.asarray(N, dtype=np.float64), P.shape)
    f = np.clip((P - np.asarray(origin)) / cell, 0.0, dims - 1.0)
    base = np.minimum(np.floor(f), np.maximum(dims - 2.0, 0.0))
    t = f - base
    texels = np.zeros((*P.shape[:-1], 3, 4))
    far = np.asarray(far, dtype=np.float64)
    for k in range(8):
        corner = np.array([k & 1, (k >> 1) & 1, k >> 2], dtype=np.float64)
        c = np.minimum(base + corner, dims - 1.0).astype(np.int64)
        w = np.prod(np.where(corner > 0, t, 1.0 - t), axis=-1)
        index = c[..., 0] + int(dims[0]) * (c[..., 1] + int(dims[1]) * c[..., 2])
        texels += w[..., None, None] * far[index]
    xy, z_sum, rgb = texels[..., 0, :], texels[..., 1, :], texels[..., 2, :3]
    n2 = N * N
    cube = (
        n2[..., 0] * np.where(N[..., 0] >= 0.0, xy[..., 0], xy[..., 1])
        + n2[..., 1] * np.where(N[..., 1] >= 0.0, xy[..., 2], xy[..., 3])
        + n2[..., 2] * np.where(N[..., 2] >= 0.0, z_sum[..., 0], z_sum[..., 1])
    )
    lit = z_sum[..., 2] > 0.0
    scale = np.where(lit, cube / np.where(lit, z_sum[..., 2], 1.0), 0.0)
    return rgb * scale[..., None]
