"""The bloom's passes on the GPU against their float64 twins (reference/bloom.py), over an
HDR image with a firefly, odd sizes and light at the frame's corner (devkit/post_probe.py);
the dual chain's light against the Size; the separable Gaussian against the 7 x 7.
Tolerance: 1e-5 of the image's peak (float32 sums of a few hundred terms)."""

import numpy as np
import pytest

from devkit.post_probe import assert_close, hdr_image, post
from lucent.core.post.post_options import BloomOptions
from lucent.core.scene_data import RenderSettings
from lucent.reference import bloom as twin


@pytest.mark.parametrize(
    "options",
    [
        BloomOptions(threshold=0.8, knee=0.5, strength=0.3, tint=(1.0, 0.8, 0.6), size=0.5),
        BloomOptions(threshold=1.0, knee=0.0, maximum=20.0, scatter=False, size=0.2),
        BloomOptions(threshold=0.0, knee=0.0, strength=1.0, size=1.0),
    ],
    ids=["scatter", "add_clamp", "no_threshold"],
)
def test_dual_chain_matches_its_twin(options):
    color = hdr_image()
    h, w = color.shape[:2]
    levels = twin.chain_length(w, h, options.size)
    canvas, offset = twin.dual_canvas(w, h, levels)
    top = "bloom_up[1]" if levels > 1 else "bloom_down[1]"
    [(image, read, names, _ev)] = post(
        color, [RenderSettings(bloom=options)], ("bloom_highlights", "bloom_down[1]", top)
    )
    assert names[0] == "bloom_highlights" and names[-1] == "post_composite"
    assert sum(n.startswith("bloom_down") for n in names) == levels
    highlight = twin.on_canvas(
        twin.highlights(color, options.threshold, options.knee, options.maximum), canvas, offset
    )
    assert_close(read["bloom_highlights"], highlight, "highlights")
    karis = not options.scatter
    assert_close(read["bloom_down[1]"], twin.downsample13(highlight, karis), "first downsample")
    bloom = twin.dual_bloom(highlight, levels, karis)
    assert_close(read[top] / levels, bloom, "chain")
    reference = twin.composite_dual(
        color, bloom, highlight, options.strength, options.tint, options.scatter, offset
    )
    assert_close(image, reference, "composite")


@pytest.mark.parametrize("kernel_2d", [False, True], ids=["separable", "7x7"])
def test_thesis_chain_matches_its_twin(kernel_2d):
    color = hdr_image()
    options = BloomOptions(method="THESIS", threshold=0.5, strength=0.5, tint=(0.5, 1.0, 1.0))
    options = BloomOptions(**{**options.__dict__, "kernel_2d": kernel_2d})
    [(image, read, names, _ev)] = post(
        color, [RenderSettings(bloom=options)], ("bloom_box", "bloom_blurred")
    )
    assert names == (
        ["bloom_box", "bloom_blur", "post_composite"]
        if kernel_2d
        else ["bloom_box", "bloom_blur_x", "bloom_blur_y", "post_composite"]
    )
    box = twin.box4(color)
    assert_close(read["bloom_box"], box, "1/16 box")
    blurred = twin.gauss7_2d(box) if kernel_2d else twin.gauss7_separable(box)
    assert_close(read["bloom_blurred"], blurred, "Gaussian")
    assert_close(image, twin.composite_thesis(color, blurred, 0.5, 0.5, options.tint), "composite")


def test_the_separable_gaussian_is_the_7x7():
    """The thesis's claim (7.3.3), in float64 (the kernel is the outer product of its 1D
    weights, so the two are one sum regrouped) and on the GPU (float32 rounding apart)."""
    color = hdr_image()
    box = twin.box4(color.astype(np.float64))
    np.testing.assert_allclose(twin.gauss7_separable(box), twin.gauss7_2d(box), rtol=0, atol=1e-12)
    results = post(
        color,
        [RenderSettings(bloom=BloomOptions(method="THESIS", kernel_2d=k)) for k in (False, True)],
        ("bloom_blurred",),
    )
    separable, full = (r[1]["bloom_blurred"] for r in results)
    assert_close(separable, full, "separable against 7x7")


def test_dual_chains_light_does_not_depend_on_the_size():
    """A 12 px disc of 20 in the middle of a 480 x 270 frame: the chain's light over its
    canvas over the highlights', at Size 0.05 ... 1 (3 to 6 levels), within 1 % (measured
    0.46 % at the most); Scatter keeps the frame's light while nothing reaches its edge."""
    h, w = 270, 480
    color = np.ones((h, w, 4), np.float32)
    color[..., :3] = 0.0
    yy, xx = np.mgrid[0:h, 0:w]
    color[(xx - 200.5) ** 2 + (yy - 130.5) ** 2 < 36.0, :3] = 20.0
    sizes = (0.05, 0.1, 0.25, 0.5, 1.0)
    settings = [RenderSettings(bloom=BloomOptions(size=s, strength=1.0)) for s in sizes]
    targets = ("bloom_highlights", "bloom_up[1]")
    ratios = {}
    for size, (image, read, _names, _ev) in zip(sizes, post(color, settings, targets), strict=True):
        levels = twin.chain_length(w, h, size)
        chain = 4.0 * read["bloom_up[1]"][..., :3].sum() / levels
        ratios[size] = chain / read["bloom_highlights"][..., :3].sum()
        if size <= 0.1:
            assert abs(image[..., :3].sum() / color[..., :3].sum() - 1.0) < 1e-3
    print({k: round(v, 5) for k, v in ratios.items()})
    assert max(abs(r - 1.0) for r in ratios.values()) < 0.01
