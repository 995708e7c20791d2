"""Float64 twin of shaders/texture_sampling.glsl: Blender's Linear + Repeat image lookup."""

import numpy as np


def texel_wrap(i, size) -> np.ndarray:
    """Twin of texel_wrap(vec2 i, ivec2 size): integer texel index wrapped into [0, size)."""
    return np.mod(np.asarray(i, dtype=np.float64).astype(np.int64), size)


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


def texture_linear_repeat(pixels, uv, decode_srgb=False) -> np.ndarray:
    """Twin of texture_linear_repeat(sampler2D, vec2 uv) -> (..., channels).

    `pixels` (height, width, channels) as uploaded to the GPU texture: pixels[y, x] is texel
    (x, y), row 0 at v = 0 (bottom-up, as TextureData stores them).
    """
    pixels = np.asarray(pixels, dtype=np.float64)
    uv = np.asarray(uv, dtype=np.float64)
    size = np.array([pixels.shape[1], pixels.shape[0]])
    st = uv * size - 0.5
    base = np.floor(st)
    f = st - base
    a = texel_wrap(base, size)
    b = a + 1
    b = np.where(b >= size, b - size, b)
    c00 = pixels[a[..., 1], a[..., 0]]
    c10 = pixels[a[..., 1], b[..., 0]]
    c01 = pixels[b[..., 1], a[..., 0]]
    c11 = pixels[b[..., 1], b[..., 0]]
    fx, fy = f[..., :1], f[..., 1:2]

    def mix(x, y, t):  # GLSL mix: x * (1 - t) + y * t
        return x * (1.0 - t) + y * t

    filtered = mix(mix(c00, c10, fx), mix(c01, c11, fx), fy)
    # texture_srgb_linear_repeat: the bytes filtered, then decoded (as Cycles does)
    return srgb_to_linear(filtered) if decode_srgb else filtered
