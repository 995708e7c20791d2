"""Sub-pixel sample positions for anti-aliasing, distributed like Blender's pixel filter.

Blender (Cycles and EEVEE) filters with a Blackman-Harris window of width `filter_size`
pixels, applied separably by importance sampling: sample positions are drawn with the filter
as their density and then averaged with equal weights. Lucent does the same with a
low-discrepancy R2 sequence (Roberts 2018) so that 8 samples cover the footprint evenly.
Sample 0 is the pixel centre, so one sample is plain rasterisation.
"""

import numpy as np

_TABLE_SIZE = 4096
# R2 sequence generators: 1/g and 1/g^2 for the plastic number g (Roberts 2018).
_PLASTIC = 1.32471795724474602596
_R2 = np.array([1.0 / _PLASTIC, 1.0 / _PLASTIC**2])


def blackman_harris(x: np.ndarray, width: float) -> np.ndarray:
    """Cycles' film filter weight at offset x in [-width/2, width/2] pixels."""
    t = 2.0 * np.pi * (x / width + 0.5)
    return 0.35875 - 0.48829 * np.cos(t) + 0.14128 * np.cos(2 * t) - 0.01168 * np.cos(3 * t)


def _inverse_cdf(u: np.ndarray, width: float) -> np.ndarray:
    x = np.linspace(-0.5 * width, 0.5 * width, _TABLE_SIZE)
    cdf = np.cumsum(blackman_harris(x, width))
    cdf = (cdf - cdf[0]) / (cdf[-1] - cdf[0])
    return np.interp(u, cdf, x)


def sample_offsets(count: int, filter_size: float) -> np.ndarray:
    """(count, 2) offsets in pixels from the pixel centre."""
    if count < 1:
        raise ValueError("at least one AA sample is needed")
    index = np.arange(count)[:, None]
    u = np.mod(0.5 + index * _R2[None, :], 1.0)
    if filter_size <= 0.0:
        return np.zeros((count, 2))
    return _inverse_cdf(u, filter_size)


def jitter_projection(projection: np.ndarray, offset_px, width: int, height: int) -> np.ndarray:
    """Move the sample point by `offset_px` from the pixel centre (perspective or ortho).

    Sampling at centre + offset means shifting the image by -offset in clip space."""
    shift = np.eye(4)
    shift[0, 3] = -2.0 * offset_px[0] / width
    shift[1, 3] = -2.0 * offset_px[1] / height
    return shift @ projection
