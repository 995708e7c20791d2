"""Sub-pixel sample positions for anti-aliasing, distributed like Blender's pixel filter.

Blender filters with a Blackman-Harris window whose *radius* is `filter_size` pixels (Cycles
doubles the width it is given for this filter, film.cpp; measured against Cycles in
docs/ACCURACY.md), applied separably by importance sampling: sample positions are drawn with
the filter as their density and averaged with equal weights. Lucent does the same with a
low-discrepancy R2 sequence (Roberts 2018) made antithetic: every sample u comes with its
mirror 1 - u, so the mean offset is exactly zero and the image is not shifted. An odd count
adds the pixel centre, so one sample is plain rasterisation.
"""

import numpy as np

_TABLE_SIZE = 4097
# R2 sequence generators: 1/g and 1/g^2 for the plastic number g (Roberts 2018).
_PLASTIC = 1.32471795724474602596
_R2 = np.array([1.0 / _PLASTIC, 1.0 / _PLASTIC**2])


def blackman_harris(x: np.ndarray, radius: float) -> np.ndarray:
    """Blackman-Harris window on [-radius, radius] (Cycles' filter_func_blackman_harris with
    width 2 * radius)."""
    t = 2.0 * np.pi * (x / (2.0 * radius) + 0.5)
    return 0.35875 - 0.48829 * np.cos(t) + 0.14128 * np.cos(2 * t) - 0.01168 * np.cos(3 * t)


def _inverse_cdf(u: np.ndarray, radius: float) -> np.ndarray:
    x = np.linspace(-radius, radius, _TABLE_SIZE)
    w = blackman_harris(x, radius)
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]))])  # trapezoid rule
    cdf /= cdf[-1]
    # The filter is even, so its inverse CDF is odd about u = 1/2: averaging both halves
    # puts u = 1/2 exactly on the pixel centre and mirrored u exactly opposite.
    return 0.5 * (np.interp(u, cdf, x) - np.interp(1.0 - u, cdf, x))


def _antithetic_r2(count: int) -> np.ndarray:
    pairs = np.arange(1, count // 2 + 1)[:, None]
    u = np.mod(0.5 + pairs * _R2[None, :], 1.0)
    mirrored = np.stack([u, 1.0 - u], axis=1).reshape(-1, 2)
    if count % 2:
        mirrored = np.concatenate([[[0.5, 0.5]], mirrored])
    return mirrored


def sample_offsets(count: int, filter_size: float) -> np.ndarray:
    """(count, 2) offsets in pixels from the pixel centre; `filter_size` is the radius."""
    if count < 1:
        raise ValueError("at least one AA sample is needed")
    if filter_size <= 0.0:
        return np.zeros((count, 2))
    return _inverse_cdf(_antithetic_r2(count), filter_size)


def jitter_projection(projection: np.ndarray, offset_px, width: int, height: int) -> np.ndarray:
    """Move the sample point by `offset_px` from the pixel centre (perspective or ortho).

    Sampling at centre + offset means shifting the image by -offset in clip space."""
    shift = np.eye(4)
    shift[0, 3] = -2.0 * offset_px[0] / width
    shift[1, 3] = -2.0 * offset_px[1] / height
    return shift @ projection
