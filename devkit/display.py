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


def save_panels(path, panels, size, columns=None):
    """A figure of labelled pictures [(label, scene-linear (h, w, >= 3) rows top-down)], each
    `size` (width, height), `columns` a row (all in one row by default), as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    columns = columns or len(panels)
    rows = -(-len(panels) // columns)
    gap, label_h = 6, 26
    width = columns * (size[0] + gap) - gap
    cell_h = size[1] + label_h
    image = np.full((rows * cell_h + (rows - 1) * gap, width, 3), 255, np.uint8)
    for k, (_label, rgb) in enumerate(panels):
        x0 = (k % columns) * (size[0] + gap)
        y0 = (k // columns) * (cell_h + gap) + label_h
        image[y0 : y0 + size[1], x0 : x0 + size[0]] = to_display_bytes(rgb[..., :3])
    dpi = 100
    fig = plt.figure(figsize=(width / dpi, image.shape[0] / dpi), dpi=dpi)
    fig.figimage(image, 0, 0)
    for k, (label, _rgb) in enumerate(panels):
        x = ((k % columns) * (size[0] + gap) + 6) / width
        y = 1 - ((k // columns) * (cell_h + gap) + 18) / image.shape[0]
        fig.text(x, y, label, fontsize=11)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
