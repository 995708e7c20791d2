"""Float64 twins of the exposure meter and the grades (shaders/post/exposure_meter_frag.glsl,
composite_frag.glsl): the frame's log2 luminance, its trimmed mean between two percentiles,
the exposure that brings it to middle grey (docs/POST.md "Exposure")."""

import numpy as np

from .guards import load_defines

_SAMPLING = load_defines("post/post_sampling.glsl")
LUMA = np.array([_SAMPLING[f"LUCENT_LUMA_{c}"] for c in "RGB"])
MIN_LUMINANCE = float(
    load_defines("post/exposure_meter_frag.glsl")["LUCENT_EXPOSURE_MIN_LUMINANCE"]
)
MIDDLE_GREY = 0.18  # the metered mean's target (the 18 % card light meters are calibrated to)
BLOCK = 4  # the meter's blocks, in pixels each way
# The sepia tone's rows (composite_frag.glsl LUCENT_SEPIA).
SEPIA = np.array([[0.393, 0.769, 0.189], [0.349, 0.686, 0.168], [0.272, 0.534, 0.131]])


def log_luminance(color):
    """(log2 luminance, covered) per pixel: luminance floored at MIN_LUMINANCE; alpha > 0."""
    color = np.asarray(color, np.float64)
    y = color[..., :3] @ LUMA
    return np.log2(np.maximum(y, MIN_LUMINANCE)), color[..., 3] > 0.0


def block_log_luminance(color):
    """(sum of log2 luminance, count) of the covered pixels of each 4 x 4 block: the meter."""
    values, covered = log_luminance(color)
    h, w = values.shape
    bh, bw = -(-h // BLOCK), -(-w // BLOCK)
    padded = np.zeros((bh * BLOCK, bw * BLOCK))
    counts = np.zeros_like(padded)
    padded[:h, :w] = np.where(covered, values, 0.0)
    counts[:h, :w] = covered
    blocks = (bh, BLOCK, bw, BLOCK)
    return padded.reshape(blocks).sum(axis=(1, 3)), counts.reshape(blocks).sum(axis=(1, 3))


def trimmed_mean(values, weights, low_percent, high_percent):
    """The weighted mean of `values` between the low and high weighted percentiles (the
    straddling values by the part of their weight inside); the value at the percentile when
    the two meet; None without weight."""
    values, weights = np.ravel(values), np.ravel(weights).astype(np.float64)
    keep = weights > 0.0
    values, weights = values[keep], weights[keep]
    if values.size == 0:
        return None
    order = np.argsort(values, kind="stable")
    values, weights = values[order], weights[order]
    end = np.cumsum(weights)
    start = end - weights
    lo, hi = low_percent / 100.0 * end[-1], high_percent / 100.0 * end[-1]
    kept = np.clip(np.minimum(end, hi) - np.maximum(start, lo), 0.0, None)
    if kept.sum() <= 0.0:
        return float(values[min(np.searchsorted(end, lo), values.size - 1)])
    return float((kept * values).sum() / kept.sum())


def exposure_ev(log_average, options) -> float:
    """The exposure (stops) bringing the metered mean to middle grey, compensated, clamped;
    0 for a frame with nothing metered."""
    if log_average is None:
        return 0.0
    ev = np.log2(MIDDLE_GREY) - log_average + options.compensation
    return float(np.clip(ev, options.min_ev, options.max_ev))


def metered_ev(sums, counts, options) -> float:
    """The meter's exposure from its blocks (each block's mean, weighted by its pixels),
    adapted from the redraw before where the options carry one."""
    means = np.divide(sums, counts, out=np.zeros_like(sums), where=counts > 0)
    target = exposure_ev(
        trimmed_mean(means, counts, options.low_percent, options.high_percent), options
    )
    return adapted_ev(target, options)


def adapted_ev(target, options) -> float:
    """The eye's exposure `elapsed` seconds after `previous_ev`, moving exponentially towards
    `target` at speed_up (a brighter scene: the exposure falls) or speed_down per second; the
    target itself without a previous exposure."""
    previous = options.previous_ev
    if previous is None or not np.isfinite(options.elapsed):
        return float(target)
    rate = options.speed_up if target < previous else options.speed_down
    return float(previous + (target - previous) * (1.0 - np.exp(-options.elapsed * rate)))


def pixel_ev(color, options) -> float:
    """The same exposure from every pixel's own log luminance (what the blocks approximate)."""
    values, covered = log_luminance(color)
    return exposure_ev(
        trimmed_mean(values, covered, options.low_percent, options.high_percent), options
    )


def grade(color, mode):
    """The colour grade of composite_frag.glsl (after the exposure)."""
    color = np.array(color, np.float64)
    if mode == "GREYSCALE":
        color[..., :3] = (color[..., :3] @ LUMA)[..., None]
    elif mode == "SEPIA":
        color[..., :3] = color[..., :3] @ SEPIA.T
    return color


def grade_lut(color, lut):
    """Twin of grade_lut (shaders/post/grade_lut.glsl): the strip LUT `lut` ((N, N^2, 4)
    values, rows bottom-up) on the sRGB-encoded colour clamped to [0, 1], trilinear, decoded."""
    from .bloom import bilinear_points
    from .texture_sampling import linear_to_srgb, srgb_to_linear

    color = np.array(color, np.float64)
    lut = np.asarray(lut, np.float64)
    n = lut.shape[0]
    encoded = linear_to_srgb(np.clip(color, 0.0, 1.0))[..., :3] * (n - 1.0)
    slice_ = np.minimum(np.floor(encoded[..., 2]), n - 2.0)
    f = (encoded[..., 2] - slice_)[..., None]
    x, y = encoded[..., 0] + 0.5, encoded[..., 1] + 0.5
    low = bilinear_points(lut, x + slice_ * n, y)[..., :3]
    high = bilinear_points(lut, x + (slice_ + 1.0) * n, y)[..., :3]
    mixed = np.concatenate([low * (1.0 - f) + high * f, np.ones(f.shape)], axis=-1)
    out = color.copy()
    out[..., :3] = srgb_to_linear(mixed)[..., :3]
    return out
