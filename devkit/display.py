"""Linear light to sRGB for pictures and FLIP (IEC 61966-2-1, clipped to [0, 1]): one home for
the scripts' galleries and reports."""

import numpy as np


def to_display(rgb) -> np.ndarray:
    """Scene-linear RGB -> sRGB-encoded floats in [0, 1]."""
    c = np.clip(rgb, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)


def to_display_bytes(rgb) -> np.ndarray:
    """Scene-linear RGB -> sRGB bytes, rounded."""
    return (255.0 * to_display(rgb) + 0.5).astype(np.uint8)
