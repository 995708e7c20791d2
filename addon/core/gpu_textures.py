"""Image textures on the GPU, kept by key between frames."""

import gpu


class GpuTextureCache:
    def __init__(self):
        self._textures = {}

    def get(self, texture_data):
        tex = self._textures.get(texture_data.key)
        if tex is None:
            pixels = texture_data.pixels
            height, width = pixels.shape[:2]
            buffer = gpu.types.Buffer("FLOAT", pixels.size, pixels.ravel())
            tex = gpu.types.GPUTexture((width, height), format="RGBA32F", data=buffer)
            self._textures[texture_data.key] = tex
        return tex

    def keep_only(self, keys):
        for key in set(self._textures) - set(keys):
            del self._textures[key]

    def clear(self):
        self._textures.clear()
