"""Reading GPU textures back into NumPy."""

import numpy as np


def read_texture(texture, channels: int) -> np.ndarray:
    """(height, width, channels) float32, rows bottom-up.

    The gpu Buffer's multi-dimensional buffer protocol has wrong strides in Blender 5.0,
    so it is flattened before NumPy sees it.
    """
    buffer = texture.read()
    buffer.dimensions = texture.width * texture.height * channels
    return np.asarray(buffer, dtype=np.float32).reshape(texture.height, texture.width, channels)
