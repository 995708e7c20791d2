"""Image textures on the GPU, uploaded once per key: float images as RGBA32F, 8-bit images as
RGBA8 (their sRGB transfer decoded per texel in the shader, texture_sampling.glsl)."""

import gpu
import numpy as np

from .keyed_cache import KeyedGpuCache


def make_texture(texture_data):
    if texture_data.pixels is not None:
        data, fmt = texture_data.pixels, "RGBA32F"
    else:
        # Blender converts the float buffer to the texture's 8-bit format on upload; the
        # values are k / 255, so every byte arrives unchanged.
        data, fmt = texture_data.texels8.astype(np.float32) / np.float32(255.0), "RGBA8"
    height, width = data.shape[:2]
    buffer = gpu.types.Buffer("FLOAT", data.size, data.ravel())
    return gpu.types.GPUTexture((width, height), format=fmt, data=buffer)


class GpuTextureCache(KeyedGpuCache):
    def __init__(self):
        super().__init__(make_texture)


def _table_texture(values):
    """A 2D table as an RGBA32F texture, the values in red (rows bottom-up = table rows)."""
    height, width = values.shape
    data = np.zeros((height, width, 4), np.float32)
    data[..., 0] = values
    buffer = gpu.types.Buffer("FLOAT", data.size, data.ravel())
    return gpu.types.GPUTexture((width, height), format="RGBA32F", data=buffer)


def make_ggx_tables():
    """(ggx_E 32 x 32, gen_schlick_ior_s as 16 layers of 16 x 16 side by side)."""
    from ...reference.principled_tables import tables

    t = tables()
    s_ior = t["ggx_gen_schlick_ior_s"]  # (z, mu, rough)
    side_by_side = np.concatenate(list(s_ior), axis=1)  # (mu, z * 16 + rough)
    return _table_texture(t["ggx_E"]), _table_texture(side_by_side)
