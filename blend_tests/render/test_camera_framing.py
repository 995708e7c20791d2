"""Camera framing: Lucent's silhouettes against EEVEE renders of the same camera.

Target (the foundation issue): perspective and orthographic, sensor fit, lens shift, clip
range, pixel aspect and resolution percentage frame the image exactly as EEVEE and Cycles do;
a silhouette differs from EEVEE's by at most 1 px.

Both engines render with a transparent film, and a pixel is inside the silhouette where its
alpha exceeds 0.5. Lucent renders with aa_samples = 1 (pixel centres exactly); EEVEE with a
few TAA samples, whose filtered alpha crosses 0.5 where the edge passes the pixel centre.
`silhouette_metrics` then measures
- pixels outside the band: silhouette pixels that differ and are not next to the reference's
  boundary (a displacement over 1 px anywhere shows up here),
- the centroid shift of the silhouettes, in px, and
- the mean boundary displacement: area difference / boundary length, in px.
A half-pixel framing error passes the first check but not the other two.

EEVEE costs seconds per render here, so every camera setting is covered by a handful of
grouped cases. The render-border tests compare Lucent with itself (border vs full frame).
"""

import numpy as np
import pytest

from devkit.builders import EEVEE
from devkit.framing_scene import CASES, build_scene, render_alpha, silhouette_metrics
from devkit.render_io import render_passes

MAX_CENTROID_SHIFT_PX = 0.25
MAX_MEAN_DISPLACEMENT_PX = 0.25


@pytest.mark.slow
@pytest.mark.parametrize("case", list(CASES))
def test_silhouette_matches_eevee(case, tmp_path):
    eevee = render_alpha(EEVEE, tmp_path, case)
    lucent = render_alpha("LUCENT", tmp_path, case)
    width, height, _camera, render = CASES[case]
    percentage = render.get("resolution_percentage", 100) / 100.0
    expected_shape = (int(height * percentage), int(width * percentage))
    assert lucent.shape == eevee.shape == expected_shape
    m = silhouette_metrics(lucent, eevee)
    detail = f"{case}: {m}"
    assert m["shapes"] >= 2, detail
    assert m["outside_band"] == 0, detail
    assert m["centroid_shift"] <= MAX_CENTROID_SHIFT_PX, detail
    assert m["mean_displacement"] <= MAX_MEAN_DISPLACEMENT_PX, detail


def test_clip_range_cuts_the_scene(tmp_path):
    """The clip case must clip: its near and its far plane each remove part of the scene."""
    case = "pixel_aspect_clip_percentage"
    width, height, camera, render = CASES[case]

    def silhouette(clip_start, clip_end):
        settings = {**camera, "clip_start": clip_start, "clip_end": clip_end}
        scene = build_scene("LUCENT", width, height, settings, render)
        return render_passes(scene, tmp_path, "clip")["Combined"][..., 3] > 0.5

    both = silhouette(camera["clip_start"], camera["clip_end"])
    near = silhouette(camera["clip_start"], 100.0)
    far = silhouette(0.1, camera["clip_end"])
    unclipped = silhouette(0.1, 100.0)
    assert (unclipped & ~near).sum() >= 10  # the near plane cuts the small box and the rod
    assert (unclipped & ~far).sum() >= 30  # the far plane cuts the turned box, bar and rod
    assert np.array_equal(both, near & far)


# -- render border ---------------------------------------------------------------------------


def _border_scene(width=96, height=64):
    scene = build_scene("LUCENT", width, height)
    scene.lucent.aa_samples = 8  # the default: jittered samples must line up too
    scene.view_layers[0].use_pass_z = True
    return scene


@pytest.mark.parametrize(
    "border, crop",
    [
        pytest.param((0.0, 0.55, 0.0, 0.7), True, id="origin-crop"),
        pytest.param((0.0, 0.55, 0.0, 0.7), False, id="origin-full-frame"),
        pytest.param((0.23, 0.71, 0.12, 0.83), True, id="offset-crop"),
        pytest.param((0.23, 0.71, 0.12, 0.83), False, id="offset-full-frame"),
        pytest.param((0.5, 1.0, 0.6, 1.0), True, id="top-right-crop"),
    ],
)
def test_render_border_matches_full_render(border, crop, tmp_path):
    scene = _border_scene()
    full = render_passes(scene, tmp_path, "full")
    width, height = scene.render.resolution_x, scene.render.resolution_y
    render = scene.render
    render.use_border = True
    render.border_min_x, render.border_max_x, render.border_min_y, render.border_max_y = border
    render.use_crop_to_border = crop
    part = render_passes(scene, tmp_path, "border")

    # Blender truncates border * size to whole pixels; rows here run top to bottom.
    x0, x1 = int(border[0] * width), int(border[1] * width)
    y0, y1 = int(border[2] * height), int(border[3] * height)
    rows = slice(height - y1, height - y0)
    cols = slice(x0, x1)
    for name in ("Combined", "Depth"):
        expected = full[name][rows, cols]
        got = part[name] if crop else part[name][rows, cols]
        assert part[name].shape[:2] == ((y1 - y0, x1 - x0) if crop else (height, width))
        assert expected.shape == got.shape
        np.testing.assert_allclose(got, expected, rtol=1e-4, atol=1e-5, err_msg=name)
    if not crop:
        outside = np.ones((height, width), dtype=bool)
        outside[rows, cols] = False
        assert np.abs(part["Combined"][outside]).max() == 0.0
