"""Boolean image helpers shared by the tests (NumPy only; no SciPy here)."""

import numpy as np


def shift(a, dy, dx, fill):
    """a moved so that out[y, x] = a[y + dy, x + dx]; `fill` where that falls outside."""
    out = np.full_like(a, fill)
    h, w = a.shape[:2]
    out[max(-dy, 0) : h - max(dy, 0), max(-dx, 0) : w - max(dx, 0)] = a[
        max(dy, 0) : h - max(-dy, 0), max(dx, 0) : w - max(-dx, 0)
    ]
    return out


def dilate(mask, radius):
    """Grow a boolean mask by `radius` px (square neighbourhood)."""
    out = mask.copy()
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            out |= shift(mask, dy, dx, False)
    return out
