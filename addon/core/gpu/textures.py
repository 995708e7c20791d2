"""Image textures on the GPU, kept by key between frames."""

import gpu

from .keyed_cache import KeyedGpuCache


def make_texture(texture_data):
    pixels = texture_data.pixels
    height, width = pixels.shape[:2]
    buffer = gpu.types.Buffer("FLOAT", pixels.size, pixels.ravel())
    return gpu.types.GPUTexture((width, height), format="RGBA32F", data=buffer)


class GpuTextureCache(KeyedGpuCache):
    def __init__(self):
        super().__init__(make_texture)
