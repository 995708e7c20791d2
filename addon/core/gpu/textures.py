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
