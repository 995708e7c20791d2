"""The thin lens of core/camera_lens.py (depth of field by accumulation): the aperture's points
cover Cycles' disc or polygon uniformly, the sheared frustum keeps the plane in focus in place
and spreads a point elsewhere over the circle of confusion Blender's formula gives."""

import math

import numpy as np

from lucent.core.camera_lens import (
    LensData,
    aperture_offsets,
    circle_of_confusion_px,
    lens_view_projection,
)


def _perspective(lens_mm=50.0, sensor=36.0, near=0.1, far=100.0):
    f = 2.0 * lens_mm / sensor
    p = np.zeros((4, 4))
    p[0, 0] = p[1, 1] = f
    p[2, 2], p[2, 3] = -(far + near) / (far - near), -2 * far * near / (far - near)
    p[3, 2] = -1.0
    return p


def test_the_disc_is_covered_uniformly():
    lens = LensData(aperture_radius=0.02, focus_distance=3.0)
    points = aperture_offsets(lens, 256)
    r = np.linalg.norm(points, axis=1)
    assert r.max() <= 0.02 + 1e-12
    np.testing.assert_allclose(points.mean(axis=0), 0.0, atol=4e-4)
    # Uniform over the disc: E[r^2] = R^2 / 2; a quarter of the points within R / 2.
    np.testing.assert_allclose(np.mean(r**2), 0.02**2 / 2, rtol=0.02)
    assert abs(np.mean(r < 0.01) - 0.25) < 0.02


def test_blades_give_cycles_polygon_and_ratio_squeezes_x():
    lens = LensData(aperture_radius=1.0, focus_distance=3.0, blades=5, rotation=0.3)
    points = aperture_offsets(lens, 512)
    angle = np.arctan2(points[:, 1], points[:, 0]) - 0.3
    # Inside the pentagon on the unit circle whose edges face 0.3 + 2 pi k / 5 (Cycles'
    # triangles, centre and corners at +-pi / 5, turned by Rotation + k 2 pi / 5).
    sector = np.mod(angle + math.pi / 5, 2 * math.pi / 5) - math.pi / 5
    # (Centred by their mean: within 0.5 % of the radius of it at 512 points.)
    assert np.all(np.linalg.norm(points, axis=1) * np.cos(sector) <= math.cos(math.pi / 5) + 5e-3)
    assert np.linalg.norm(points, axis=1).max() > 0.9  # it reaches the corners
    squeezed = aperture_offsets(LensData(1.0, 3.0, ratio=2.0), 1024)
    np.testing.assert_allclose(np.abs(squeezed[:, 0]).max(), 0.5, atol=0.02)
    np.testing.assert_allclose(np.abs(squeezed[:, 1]).max(), 1.0, atol=0.02)


def test_the_plane_in_focus_stays_and_a_point_elsewhere_moves_by_the_coc():
    width = 200
    projection = _perspective()
    lens = LensData(aperture_radius=0.025, focus_distance=4.0)
    for depth, moves in ((4.0, False), (1.5, True), (12.0, True)):
        point = np.array([0.3, -0.2, -depth, 1.0])  # camera space
        base = projection @ point
        base_px = base[:2] / base[3] * width / 2
        offset = np.array([lens.aperture_radius, 0.0])  # the disc's edge
        view, proj = lens_view_projection(np.eye(4), projection, offset, lens.focus_distance)
        seen = proj @ view @ point
        shift = np.linalg.norm(seen[:2] / seen[3] * width / 2 - base_px)
        expected = float(circle_of_confusion_px(lens, depth, projection, width))
        if moves:
            np.testing.assert_allclose(shift, expected, rtol=1e-9)
            assert shift > 1.0
        else:
            assert shift < 1e-9 and expected == 0.0


def test_the_lens_points_are_centred_at_any_count():
    """Nothing out of focus moves: the points' mean is the lens's centre, one sample is the
    centre itself (a pinhole), for the disc and for an odd count of blades."""
    for blades in (0, 5):
        lens = LensData(aperture_radius=0.03, focus_distance=2.0, blades=blades)
        for count in (1, 2, 3, 8, 9, 64):
            points = aperture_offsets(lens, count)
            assert points.shape == (count, 2)
            np.testing.assert_allclose(points.mean(axis=0), 0.0, atol=1e-15)
        np.testing.assert_array_equal(aperture_offsets(lens, 1), [[0.0, 0.0]])
