"""Float64 twins of the bloom shaders (shaders/post/bloom_*.glsl, composite_frag.glsl).

Images are (height, width, 4) arrays, rows bottom-up as the GPU stores them; every lookup
clamps its texel index into the image (clamp to edge), as the shaders' texelFetch helpers
do (shaders/post/post_sampling.glsl), so GPU and twin read the same texels.

Two chains (docs/POST.md "Bloom"):
- THESIS (thesis 7.3.3): a 4 x 4 box to 1/16 of the area, a 7 x 7 binomial Gaussian (as two
  7-tap passes or one 2D pass: equal, the kernel is the outer product of its 1D weights),
  composed as (original - B1) S1 + (blurred - B2) S2 with B1 = 0, S1 = 1.
- DUAL (Jimenez 2014, as Blender's Glare node "Bloom"): the highlights above a soft
  threshold, a 13-tap downsample chain (Karis' average on its first level against
  fireflies), tent upsamples added level by level, divided by the chain's length so that its
  light does not depend on the size setting.
"""

import numpy as np

# The binomial 7-tap Gaussian (sigma = sqrt(6 / 4) = 1.22 texels): its weights sum to 1
# exactly, so the blur keeps the light of the 1/16 image.
GAUSS7 = np.array([1.0, 6.0, 15.0, 20.0, 15.0, 6.0, 1.0]) / 64.0
# The tent of the dual chain's upsample, each way.
TENT3 = np.array([1.0, 2.0, 1.0]) / 4.0


def _fetch(image, rows, cols):
    h, w = image.shape[:2]
    return image[np.clip(rows, 0, h - 1)[:, None], np.clip(cols, 0, w - 1)[None, :]]


def around_3x3(image) -> list:
    """The nine copies of `image` shifted by -1, 0, 1 each way, clamped to its edge (the
    3 x 3 neighbourhood reductions of the post passes' twins)."""
    h, w = image.shape[:2]
    rows, cols = np.arange(h), np.arange(w)
    return [
        image[np.clip(rows + dy, 0, h - 1)[:, None], np.clip(cols + dx, 0, w - 1)[None, :]]
        for dy in (-1, 0, 1)
        for dx in (-1, 0, 1)
    ]


def half_size(n: int) -> int:
    return max(1, (n + 1) // 2)


def max_rgb(color):
    return np.max(color[..., :3], axis=-1)


def _guard():
    from .guards import load_defines

    return float(load_defines("post/post_sampling.glsl")["LUCENT_BLOOM_MIN_BRIGHTNESS"])


# Brightness below which a pixel counts as black in the knee's and the clamp's divisions
# (shaders/post/post_sampling.glsl, parsed from there).
BLOOM_MIN_BRIGHTNESS = _guard()


def highlights(color, threshold, knee, maximum=0.0):
    """The light above the threshold, by brightness max(r, g, b) with a quadratic knee of
    half-width knee * threshold (C1: zero below threshold - knee, b - threshold above
    threshold + knee); scaled so the brightness is at most `maximum` first (0: no clamp).
    Alpha is 0: the bloom is light, not coverage."""
    color = np.asarray(color, np.float64)
    b = max_rgb(color)
    if maximum > 0.0:
        color = color * (np.minimum(b, maximum) / np.maximum(b, BLOOM_MIN_BRIGHTNESS))[..., None]
        b = np.minimum(b, maximum)
    k = knee * threshold
    soft = np.clip(b - threshold + k, 0.0, 2.0 * k)
    soft = soft * soft / max(4.0 * k, BLOOM_MIN_BRIGHTNESS)
    share = np.maximum(soft, b - threshold) / np.maximum(b, BLOOM_MIN_BRIGHTNESS)
    out = color * np.maximum(share, 0.0)[..., None]
    out[..., 3] = 0.0
    return out


def _box2(image, corner_rows, corner_cols):
    """The mean of the 2 x 2 texels around each corner (corner c lies between texels c-1, c)."""
    total = 0.0
    for dr in (-1, 0):
        for dc in (-1, 0):
            total = total + _fetch(image, corner_rows + dr, corner_cols + dc)
    return total / 4.0


def downsample13(image, karis=False):
    """Jimenez's 13-tap downsample to half size (ceil): output texel X centres on the source
    corner 2X + 1; its taps are the 2 x 2 boxes at that corner + (+-1, +-1) (the inner group,
    weight 1/2) and + {0, 2 dr} x {0, 2 dc} (four corner groups, 1/8 each). Karis' average
    weighs each group's mean g by 1 / (1 + max(g)) instead, normalised."""
    h, w = image.shape[:2]
    rows, cols = 2 * np.arange(half_size(h)) + 1, 2 * np.arange(half_size(w)) + 1

    def box(dr, dc):
        return _box2(image, rows + dr, cols + dc)

    inner = sum(box(dr, dc) for dr in (-1, 1) for dc in (-1, 1)) / 4.0
    groups = [(0.5, inner)]
    for dr in (-2, 2):
        for dc in (-2, 2):
            groups.append((0.125, (box(0, 0) + box(dr, 0) + box(0, dc) + box(dr, dc)) / 4.0))
    if not karis:
        return sum(weight * mean for weight, mean in groups)
    weights = [(weight / (1.0 + max_rgb(mean)))[..., None] for weight, mean in groups]
    total = sum(wt * mean for wt, (_w, mean) in zip(weights, groups, strict=True))
    return total / sum(weights)


def bilinear(image, x, y):
    """Bilinear lookups on the grid of texel-unit positions x (columns) by y (rows), clamp to
    edge: (len(y), len(x), channels)."""
    xs, ys = np.meshgrid(np.asarray(x, np.float64), np.asarray(y, np.float64))
    return bilinear_points(image, xs, ys)


def bilinear_points(image, x, y):
    """Bilinear lookups at the points (x[k], y[k]) in texels, clamp to edge: (..., channels)."""
    qx, qy = np.asarray(x, np.float64) - 0.5, np.asarray(y, np.float64) - 0.5
    x0, y0 = np.floor(qx).astype(int), np.floor(qy).astype(int)
    fx, fy = (qx - x0)[..., None], (qy - y0)[..., None]
    h, w = image.shape[:2]

    def texel(r, c):
        return image[np.clip(r, 0, h - 1), np.clip(c, 0, w - 1)]

    a, b = texel(y0, x0), texel(y0, x0 + 1)
    c, d = texel(y0 + 1, x0), texel(y0 + 1, x0 + 1)
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy


def upsample_tent(coarse, size, factor=2.0):
    """`coarse` at `size` (height, width), `factor` times finer: the 3 x 3 tent (1 2 1 / 4 each
    way) of bilinear lookups one coarse texel apart around each fine texel's centre."""
    h, w = size
    x, y = (np.arange(w) + 0.5) / factor, (np.arange(h) + 0.5) / factor
    out = 0.0
    for i, dy in enumerate((-1.0, 0.0, 1.0)):
        for j, dx in enumerate((-1.0, 0.0, 1.0)):
            out = out + TENT3[i] * TENT3[j] * bilinear(coarse, x + dx, y + dy)
    return out


# The coarsest level keeps at least 2^this texels on the frame's smaller side: a 13-tap
# downsample to fewer sends light past the canvas's edge (measured on a spot in the middle of
# a 480 x 270 frame: 0.25 % of it into a 4-texel level, 15 % into a 2-texel one).
MIN_LEVEL_LOG2 = 2


def chain_length(width: int, height: int, size: float) -> int:
    """Levels of the dual chain: floor(log2(min(w, h) * size)) as Blender's Glare node counts
    them, at least 1, at most as many as keep the coarsest level MIN_LEVEL_LOG2 deep."""
    smallest = max(min(width, height), 2)
    wanted = int(np.floor(np.log2(max(smallest * size, 2.0))))
    return max(1, min(wanted, int(np.floor(np.log2(smallest))) - MIN_LEVEL_LOG2))


def dual_canvas(width: int, height: int, levels: int) -> tuple:
    """((width, height), (x, y)): the dual chain's canvas, the frame grown to a multiple of
    2^levels each way so that every level is exactly half the one above (a level of odd size
    would lose the light of the half texel its coarser level covers past the edge: 22 % at 7
    levels of a 480 x 270 frame, measured), and the frame's offset in it, centred: light
    spreading past the frame's edge lands in the margin, as it leaves a real frame."""
    step = 2**levels
    canvas = (-(-width // step) * step, -(-height // step) * step)
    return canvas, ((canvas[0] - width) // 2, (canvas[1] - height) // 2)


def on_canvas(image, canvas, offset):
    """`image` at `offset` in a black canvas (width, height)."""
    out = np.zeros((canvas[1], canvas[0], image.shape[2]))
    h, w = image.shape[:2]
    out[offset[1] : offset[1] + h, offset[0] : offset[0] + w] = image
    return out


def dual_bloom(highlight, levels: int, karis: bool):
    """The dual chain's bloom at half the size of `highlight` (its canvas): (the sum of the
    levels' upsamples) / levels; `karis`: Karis' average on the first level (the Add blend:
    Scatter takes none, so that the light it spreads is the light it took)."""
    downs = [downsample13(highlight, karis)]
    for _ in range(levels - 1):
        downs.append(downsample13(downs[-1]))
    up = downs[-1]
    for down in reversed(downs[:-1]):
        up = down + upsample_tent(up, down.shape[:2])
    return up / levels


def box4(image):
    """The thesis's downsample to 1/16 of the area: the mean of each 4 x 4 block (ceil size)."""
    h, w = image.shape[:2]
    rows, cols = 4 * np.arange(max(1, (h + 3) // 4)), 4 * np.arange(max(1, (w + 3) // 4))
    total = sum(_fetch(image, rows + r, cols + c) for r in range(4) for c in range(4))
    return total / 16.0


def gauss7_separable(image):
    h, w = image.shape[:2]
    rows, cols = np.arange(h), np.arange(w)
    across = sum(GAUSS7[k] * _fetch(image, rows, cols + k - 3) for k in range(7))
    return sum(GAUSS7[k] * _fetch(across, rows + k - 3, cols) for k in range(7))


def gauss7_2d(image):
    h, w = image.shape[:2]
    rows, cols = np.arange(h), np.arange(w)
    kernel = np.outer(GAUSS7, GAUSS7)
    return sum(
        kernel[i, j] * _fetch(image, rows + i - 3, cols + j - 3) for i in range(7) for j in range(7)
    )


def thesis_blur(color):
    return gauss7_separable(box4(np.asarray(color, np.float64)))


def magnify(image, size, factor):
    """`image` bilinearly at the texel centres of `size`, `factor` times finer."""
    h, w = size
    return bilinear(image, (np.arange(w) + 0.5) / factor, (np.arange(h) + 0.5) / factor)


def composite_dual(color, bloom_half, highlight, strength, tint, scatter, offset):
    """ADD: color + strength tint bloom (the Glare node's way). SCATTER: the share `strength`
    of the highlights is taken out where it was and put back spread (tint times). `bloom_half`
    and `highlight` are the canvas's; the frame lies at `offset` in it."""
    h, w = color.shape[:2]
    canvas = highlight.shape[:2]
    rows, cols = slice(offset[1], offset[1] + h), slice(offset[0], offset[0] + w)
    bloom = magnify(bloom_half, canvas, 2.0)[rows, cols]
    tint = np.append(np.asarray(tint, np.float64), 0.0)
    out = np.asarray(color, np.float64) + strength * tint * bloom
    if scatter:
        out = out - strength * highlight[rows, cols]
    return out


def composite_thesis(color, blurred, threshold, strength, tint):
    """(original - B1) S1 + max(blurred - B2, 0) S2 with B1 = 0, S1 = 1, B2 the threshold."""
    tint = np.append(np.asarray(tint, np.float64), 0.0)
    glow = np.maximum(magnify(blurred, color.shape[:2], 4.0) - threshold, 0.0)
    return np.asarray(color, np.float64) + strength * tint * glow
