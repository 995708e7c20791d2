"""Float64 twin of shaders/common/texture_sampling.glsl: Blender's Image Texture lookups
(Linear, Closest, Cubic; Repeat, Extend, Clip, Mirror; mip atlases)."""

import numpy as np


def srgb_to_linear(c) -> np.ndarray:
    """Twin of srgb_to_linear(vec4): IEC 61966-2-1 on RGB, alpha unchanged."""
    c = np.asarray(c, dtype=np.float64)
    rgb = c[..., :3]
    out = c.copy()
    out[..., :3] = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    return out


def unassociate_alpha(c) -> np.ndarray:
    """Twin of unassociate_alpha(vec4): the colour divided by an alpha other than 0 and 1."""
    c = np.asarray(c, dtype=np.float64)
    a = c[..., 3:4]
    divide = (a != 0.0) & (a != 1.0)
    out = c.copy()
    out[..., :3] = np.where(divide, c[..., :3] / np.where(divide, a, 1.0), c[..., :3])
    return out


def linear_to_srgb(c) -> np.ndarray:
    """The inverse of srgb_to_linear (IEC 61966-2-1) on RGB, alpha unchanged (CPU only: the
    mipmaps of 8-bit sRGB images are averaged in linear light, core/mip_chain.py)."""
    c = np.asarray(c, dtype=np.float64)
    rgb = np.maximum(c[..., :3], 0.0)
    out = c.copy()
    out[..., :3] = np.where(rgb <= 0.0031308, rgb * 12.92, 1.055 * rgb ** (1.0 / 2.4) - 0.055)
    return out


def texture_linear_repeat(pixels, uv, decode_srgb=False) -> np.ndarray:
    """Twin of texture_linear_repeat(sampler2D, vec2 uv) -> (..., channels); `decode_srgb`: an
    8-bit sRGB lookup, the bytes filtered, then decoded (as Cycles does).

    `pixels` (height, width, channels) as uploaded to the GPU texture: pixels[y, x] is texel
    (x, y), row 0 at v = 0 (bottom-up, as TextureData stores them).
    """
    filtered = texture_sample(pixels, uv, "Linear", "REPEAT")
    return srgb_to_linear(filtered) if decode_srgb else filtered


def texel_fetch_extended(pixels, i, extension) -> np.ndarray:
    """Twin of texel_fetch_extended: texels at integer indices i (..., 2) under an extension
    mode (material_ir.EXTENSIONS); Clip reads zero outside."""
    pixels = np.asarray(pixels, dtype=np.float64)
    size = np.array([pixels.shape[1], pixels.shape[0]])
    i = np.asarray(i, dtype=np.int64)
    if extension == "REPEAT":
        j = np.mod(i, size)
    elif extension == "MIRROR":
        m = np.mod(np.abs(i + (i < 0)), 2 * size)
        j = np.where(m >= size, 2 * size - m - 1, m)
    else:
        j = np.clip(i, 0, size - 1)
    out = pixels[j[..., 1], j[..., 0]]
    if extension == "CLIP":
        outside = np.any((i < 0) | (i >= size), axis=-1)
        out = np.where(outside[..., None], 0.0, out)
    return out


def cubic_bspline_weights(t) -> np.ndarray:
    """Twin of cubic_bspline_weights: (..., 4)."""
    t = np.asarray(t, dtype=np.float64)
    return np.stack(
        [
            (((-1.0 / 6.0) * t + 0.5) * t - 0.5) * t + 1.0 / 6.0,
            ((0.5 * t - 1.0) * t) * t + 2.0 / 3.0,
            ((-0.5 * t + 0.5) * t + 0.5) * t + 1.0 / 6.0,
            (1.0 / 6.0) * t * t * t,
        ],
        axis=-1,
    )


def texture_sample(pixels, uv, interpolation="Linear", extension="REPEAT") -> np.ndarray:
    """Twin of texture_rect_linear / _closest / _cubic on one image (level 0): Cycles'
    interp_linear, interp_closest and interp_cubic with its extension modes."""
    pixels = np.asarray(pixels, dtype=np.float64)
    uv = np.asarray(uv, dtype=np.float64)
    size = np.array([pixels.shape[1], pixels.shape[0]])
    if interpolation == "Closest":
        return texel_fetch_extended(pixels, np.floor(uv * size), extension)
    st = uv * size - 0.5
    base = np.floor(st)
    f = st - base
    a = base.astype(np.int64)
    if interpolation == "Linear":
        c = {
            d: texel_fetch_extended(pixels, a + d, extension)
            for d in ((0, 0), (1, 0), (0, 1), (1, 1))
        }
        fx, fy = f[..., :1], f[..., 1:2]
        lo = c[(0, 0)] * (1.0 - fx) + c[(1, 0)] * fx
        hi = c[(0, 1)] * (1.0 - fx) + c[(1, 1)] * fx
        return lo * (1.0 - fy) + hi * fy
    u, v = cubic_bspline_weights(f[..., 0]), cubic_bspline_weights(f[..., 1])
    out = 0.0
    for j in range(4):
        row = sum(
            u[..., i : i + 1] * texel_fetch_extended(pixels, a + (i - 1, j - 1), extension)
            for i in range(4)
        )
        out = out + v[..., j : j + 1] * row
    return out


def texture_lod_linear_repeat(atlas, uv, lod) -> np.ndarray:
    """Twin of texture_lod_linear_repeat(sampler2D atlas, vec2 uv, float lod)."""
    return texture_lod_linear(atlas, uv, lod, "REPEAT")


def texture_lod_linear(atlas, uv, lod, extension) -> np.ndarray:
    """Twin of texture_lod_linear(sampler2D atlas, vec2 uv, float lod, int extension): the mip
    atlas of core/mip_chain.py read at level of detail `lod` (per point)."""
    from ..core.mip_chain import level_count, level_origin

    atlas = np.asarray(atlas, dtype=np.float64)
    uv = np.asarray(uv, dtype=np.float64)
    width, height = (2 * atlas.shape[1] + 1) // 3, atlas.shape[0]
    levels = level_count(width, height)
    lod = np.clip(np.broadcast_to(np.asarray(lod, dtype=np.float64), uv.shape[:-1]), 0, levels - 1)
    k = np.floor(lod).astype(int)
    t = (lod - k)[..., None]

    def level(j):
        x, y = level_origin(width, height, j)
        return atlas[y : y + (height >> j), x : x + (width >> j)]

    out = np.zeros((*uv.shape[:-1], atlas.shape[2]))
    for j in np.unique(k):
        at = k == j
        c = texture_sample(level(j), uv[at], "Linear", extension)
        if j + 1 < levels:
            upper = texture_sample(level(j + 1), uv[at], "Linear", extension)
            c = np.where(t[at] > 0.0, c * (1.0 - t[at]) + upper * t[at], c)
        out[at] = c
    return out
