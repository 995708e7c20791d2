"""The camera-framing scene: separate shapes seen through every camera setting (sensor fit,
shift, orthographic, pixel aspect, clip range, percentage), for Lucent against EEVEE."""

import numpy as np

from .builders import (
    EEVEE,
    add_camera,
    add_cube,
    add_sphere,
    degrees,
    empty_scene,
    look_at_rotation,
)
from .image_masks import dilate, shift
from .render_io import render_passes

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
    if engine == EEVEE:
        scene.eevee.taa_render_samples = EEVEE_SAMPLES
    else:
        scene.lucent.aa_samples = 1
    return scene


def render_alpha(engine, folder, case) -> np.ndarray:
    width, height, camera, render = CASES[case]
    scene = build_scene(engine, width, height, camera, render)
    return render_passes(scene, folder, engine.lower())["Combined"][..., 3]


# -- silhouette metrics ----------------------------------------------------------------------


def components(mask) -> np.ndarray:
    """4-connected components of a boolean mask: labels > 0, 0 outside."""
    big = mask.size + 1
    labels = np.where(mask, np.arange(1, mask.size + 1).reshape(mask.shape), big)
    while True:
        low = labels
        for dy, dx in ((0, 1), (1, 0), (0, -1), (-1, 0)):
            low = np.minimum(low, shift(labels, dy, dx, big))
        low = np.where(mask, low, big)
        if np.array_equal(low, labels):
            return np.where(mask, labels, 0)
        labels = low


def _boundary(mask) -> np.ndarray:
    """Pixels of mask with a 4-neighbour outside it (beyond the frame counts as inside)."""
    inside = mask.copy()
    for dy, dx in ((0, 1), (1, 0), (0, -1), (-1, 0)):
        inside &= shift(mask, dy, dx, True)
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
    band = dilate(ref, 1) & dilate(~ref, 1)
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
        interior = shape & ~dilate(~shape, 2)
        if interior.sum() < 9 or (shape & frame_edge).any():
            continue
        near = dilate(shape, 2)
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
