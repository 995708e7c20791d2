"""The exposure meter and the grades on the GPU against their float64 twins
(reference/exposure.py): the meter's blocks over an HDR image with a dark half; the composite's
2^EV scale and its sepia and greyscale grades. Through Renderer.post_process, as
test_twin_bloom.py."""

import numpy as np

from devkit.post_probe import assert_close, hdr_image, post
from lucent.core.post.post_options import ExposureOptions
from lucent.core.scene_data import RenderSettings
from lucent.reference import exposure as exposure_twin


def test_the_meter_matches_its_twin_and_the_frames_log_average():
    """The meter's blocks give the frame's log average exactly (0-100 %: against every
    pixel's, NumPy, within 1e-4 EV); with percentiles the blocks' trimmed mean equals its twin;
    the composite scales by 2^EV; the grades are their twins'."""
    color = hdr_image(61, 90)
    color[:, :40, :3] *= 0.01  # a dark half
    full = ExposureOptions(low_percent=0.0, high_percent=100.0)
    trimmed = ExposureOptions(compensation=0.5)
    clamped = ExposureOptions(low_percent=0.0, high_percent=100.0, max_ev=-1.0)
    settings = [
        RenderSettings(auto_exposure=full),
        RenderSettings(auto_exposure=trimmed, color_grade="SEPIA"),
        RenderSettings(auto_exposure=clamped, color_grade="GREYSCALE"),
    ]
    results = post(color, settings)
    ev_full, ev_trimmed, ev_clamped = (r[3] for r in results)
    log_average = float(np.mean(exposure_twin.log_luminance(color)[0]))
    assert abs(ev_full - (np.log2(0.18) - log_average)) < 1e-4
    sums, counts = exposure_twin.block_log_luminance(color)
    assert abs(ev_trimmed - exposure_twin.metered_ev(sums, counts, trimmed)) < 1e-4
    assert ev_clamped == -1.0
    for (image, _read, _names, ev), grade in zip(
        results, ("NONE", "SEPIA", "GREYSCALE"), strict=True
    ):
        exposed = color.astype(np.float64) * np.array([2.0**ev] * 3 + [1.0])
        assert_close(image, exposure_twin.grade(exposed, grade), f"exposure and {grade}")
    print(
        f"10-90 %: blocks {ev_trimmed:.4f} EV, pixels {exposure_twin.pixel_ev(color, trimmed):.4f}"
    )


def _identity_lut(n):
    """The strip LUT that changes nothing: slice b, texel (r, g) holds (r, g, b) / (n - 1)."""
    values = np.ones((n, n * n, 4), np.float32)
    # Rows are g, columns are b * n + r.
    values[..., 0] = np.tile(np.arange(n), n)[None, :] / (n - 1)
    values[..., 1] = np.arange(n)[:, None] / (n - 1)
    values[..., 2] = np.repeat(np.arange(n), n)[None, :] / (n - 1)
    return values


def test_the_lut_grade_matches_its_twin_and_the_identity_lut_changes_nothing():
    """A 16^3 strip: the identity LUT gives the colour back (clamped to [0, 1]) to 1e-5; a
    random LUT's grade on the GPU is its twin's."""
    from lucent.core.post.post_options import LutData

    rng = np.random.default_rng(7)
    color = hdr_image()
    color[..., :3] = np.clip(color[..., :3], 0.0, 1.0) * rng.uniform(0.2, 1.0, (37, 53, 1))
    color = color.astype(np.float32)
    identity = _identity_lut(16)
    random = rng.uniform(0.0, 1.0, identity.shape).astype(np.float32)
    random[..., 3] = 1.0
    settings = [
        RenderSettings(color_grade="LUT", color_lut=LutData("identity", identity)),
        RenderSettings(color_grade="LUT", color_lut=LutData("random", random)),
    ]
    (same, _r, _n, _e), (graded, _r2, _n2, _e2) = post(color, settings)
    np.testing.assert_allclose(same, color, atol=1e-5)
    np.testing.assert_allclose(exposure_twin.grade_lut(color, identity), color, atol=1e-6)
    assert_close(graded, exposure_twin.grade_lut(color, random), "LUT grade")
