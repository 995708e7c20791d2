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
from render_utils import render_passes
from scene_utils import (
    add_camera,
    add_cube,
    add_sphere,
    degrees,
    empty_scene,
    look_at_rotation,
)

MAX_CENTROID_SHIFT_PX = 0.25
MAX_MEAN_DISPLACEMENT_PX = 0.25
EEVEE_SAMPLES = 32

# The camera looks along +Y from 6 m: screen x is world x and screen y world z, roughly.
CAMERA_LOCATION = (0.0, -6.0, 0.0)
CAMERA_TARGET = (0.0, 0.0, 0.0)

# name: (width, height, camera settings, render settings). Together they cover sensor fit
# AUTO / HORIZONTAL / VERTICAL on non-square frames, lens shift x and y, orthographic, pixel
# aspect, a clip range that cuts objects, and a resolution percentage.
CASES = {
    "auto_landscape_shift_xy": (96, 64, {"shift_x": 0.08, "shift_y": -0.05}, {}),
    "auto_portrait": (64, 96, {"sensor_fit": "AUTO"}, {}),
    "horizontal_portrait": (
        64,
        96,
        {"sensor_fit": "HORIZONTAL", "sensor_width": 28.0, "shift_y": 0.04},
        {},
    ),
    "vertical_landscape": (96, 64, {"sensor_fit": "VERTICAL", "sensor_height": 22.0}, {}),
    "ortho_vertical_shift": (
        96,
        64,
        {"ortho_scale": 3.2, "sensor_fit": "VERTICAL", "shift_x": -0.05, "shift_y": 0.06},
        {},
    ),
    "pixel_aspect_clip_percentage": (
        128,
        192,
        {"clip_start": 5.3, "clip_end": 6.8},
        {"pixel_aspect_x": 2.0, "pixel_aspect_y": 1.0, "resolution_percentage": 50},
    ),
}


def build_scene(engine, width, height, camera=None, render=None):
    """Separate shapes, all inside every case's frame (a silhouette the frame edge cuts would
    hide a shift): a sphere, two turned boxes, a thin upright bar at other depths, and a long
    rod running away from the camera through the clip range."""
    scene = empty_scene(width, height, engine=engine)
    add_sphere(radius=0.35, location=(0.75, 0.0, 0.45), smooth=True)
    add_cube(size=0.5, location=(-0.8, 0.8, -0.4), rotation=degrees(15, 0, 35))
    add_cube(size=0.3, location=(-0.45, -0.7, 0.6), rotation=degrees(20, 10, 0))
    add_cube(location=(0.5, 1.0, -0.55), scale=(0.14, 0.14, 0.7), rotation=degrees(0, 12, 0))
    add_cube(location=(0.0, 1.0, -0.85), scale=(0.15, 5.0, 0.15))
    settings = dict(camera or {})
    ortho_scale = settings.pop("ortho_scale", None)
    add_camera(
        location=CAMERA_LOCATION,
        rotation=look_at_rotation(CAMERA_LOCATION, CAMERA_TARGET),
        ortho_scale=ortho_scale,
        **settings,
    )
    for key, value in (render or {}).items():
        setattr(scene.render, key, value)
    scene.render.film_transparent = True
    if engine == "BLENDER_EEVEE":
        scene.eevee.taa_render_samples = EEVEE_SAMPLES
    else:
        scene.lucent.aa_samples = 1
    return scene


def render_alpha(engine, folder, case) -> np.ndarray:
    width, height, camera, render = CASES[case]
    scene = build_scene(engine, width, height, camera, render)
    return render_passes(scene, folder, engine.lower())["Combined"][..., 3]


# -- silhouette metrics ----------------------------------------------------------------------


def _shift(a, dy, dx, fill):
    out = np.full_like(a, fill)
    h, w = a.shape
    out[max(-dy, 0) : h - max(dy, 0), max(-dx, 0) : w - max(dx, 0)] = a[
        max(dy, 0) : h - max(-dy, 0), max(dx, 0) : w - max(-dx, 0)
    ]
    return out


def _grow(mask, radius=1):
    """mask grown by `radius` px (square neighbourhood)."""
    out = mask.copy()
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            out |= _shift(mask, dy, dx, False)
    return out


def components(mask) -> np.ndarray:
    """4-connected components of a boolean mask: labels > 0, 0 outside."""
    big = mask.size + 1
    labels = np.where(mask, np.arange(1, mask.size + 1).reshape(mask.shape), big)
    while True:
        low = labels
        for dy, dx in ((0, 1), (1, 0), (0, -1), (-1, 0)):
            low = np.minimum(low, _shift(labels, dy, dx, big))
        low = np.where(mask, low, big)
        if np.array_equal(low, labels):
            return np.where(mask, labels, 0)
        labels = low


def _boundary(mask) -> np.ndarray:
    """Pixels of mask with a 4-neighbour outside it (beyond the frame counts as inside)."""
    inside = mask.copy()
    for dy, dx in ((0, 1), (1, 0), (0, -1), (-1, 0)):
        inside &= _shift(mask, dy, dx, True)
    return mask & ~inside


def silhouette_metrics(test_alpha, reference_alpha, threshold=0.5) -> dict:
    """How far the test silhouette (alpha > threshold) lies from the reference's.

    outside_band: differing pixels with no opposite-class reference pixel in their 3x3
    neighbourhood, i.e. boundary displacements over 1 px. Then for each reference shape
    (connected component with a 3x3 interior after a 2 px erosion, so about 7 px across, that
    keeps 2 px off the frame's edge) and the test pixels within 2 px of it: the centroid shift
    and the mean boundary displacement (area difference / boundary length), both in px; the
    worst is kept.
    """
    test, ref = test_alpha > threshold, reference_alpha > threshold
    assert ref.any() and (~ref).any(), "the reference silhouette is empty or fills the frame"
    band = _grow(ref) & _grow(~ref)
    differ = test ^ ref
    labels = components(ref)
    frame_edge = np.ones_like(ref)
    frame_edge[2:-2, 2:-2] = False
    yy, xx = np.indices(ref.shape)

    def centroid(m):
        return np.array([xx[m].mean(), yy[m].mean()])

    shapes, centroid_shift, displacement = 0, 0.0, 0.0
    for label in np.unique(labels[labels > 0]):
        shape = labels == label
        # Skip shapes the frame cuts, and thin ones: EEVEE's filter (radius 1.5 px) blurs a
        # feature narrower than itself, which moves its 0.5 alpha contour.
        interior = shape & ~_grow(~shape, 2)
        if interior.sum() < 9 or (shape & frame_edge).any():
            continue
        near = _grow(shape, 2)
        matched = test & near
        if not matched.any():
            centroid_shift = displacement = float("inf")
            continue
        shapes += 1
        centroid_shift = max(
            centroid_shift, float(np.linalg.norm(centroid(matched) - centroid(shape)))
        )
        area_change = abs(int(matched.sum()) - int(shape.sum()))
        displacement = max(displacement, area_change / int(_boundary(shape).sum()))
    return {
        "outside_band": int((differ & ~band).sum()),
        "differing": int(differ.sum()),
        "shapes": shapes,
        "centroid_shift": centroid_shift,
        "mean_displacement": displacement,
    }


# -- tests -----------------------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("case", list(CASES))
def test_silhouette_matches_eevee(case, tmp_path):
    eevee = render_alpha("BLENDER_EEVEE", tmp_path, case)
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
