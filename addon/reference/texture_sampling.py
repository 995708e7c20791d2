"""Float64 twin of shaders/texture_sampling.glsl: Blender's Linear + Repeat image lookup."""

import numpy as np


def texture_linear_repeat(pixels, uv) -> np.ndarray:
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
    i0 = base.astype(np.int64)
    # np.mod by a positive size is the GLSL ((i % size) + size) % size: non-negative.
    a = np.mod(i0, size)
    b = np.mod(i0 + 1, size)
    c00 = pixels[a[..., 1], a[..., 0]]
    c10 = pixels[a[..., 1], b[..., 0]]
    c01 = pixels[b[..., 1], a[..., 0]]
    c11 = pixels[b[..., 1], b[..., 0]]
    fx, fy = f[..., :1], f[..., 1:2]

    def mix(x, y, t):  # GLSL mix: x * (1 - t) + y * t
        return x * (1.0 - t) + y * t

    return mix(mix(c00, c10, fx), mix(c01, c11, fx), fy)
