"""Where things are at a time of the shutter (lucent/core/shutter_time.py), without Blender:
through the frame's own matrices, rotations along the arc, scale and mirroring kept."""

import numpy as np
import pytest

from lucent.core.shutter_time import matrix_at, matrix_path, sample_time


def _turned(angle, scale=(1.0, 1.0, 1.0), at=(0.0, 0.0, 0.0)):
    c, s = np.cos(angle), np.sin(angle)
    m = np.eye(4)
    m[:3, :3] = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ np.diag(scale)
    m[:3, 3] = at
    return m


def test_a_turn_goes_along_its_arc_through_the_frame():
    opened, current, closed = _turned(0.0), _turned(np.pi / 4), _turned(np.pi / 2)
    for t, angle in ((0.0, 0.0), (0.25, np.pi / 8), (0.5, np.pi / 4), (0.75, 3 * np.pi / 8)):
        np.testing.assert_allclose(
            matrix_at(opened, current, closed, t), _turned(angle), atol=1e-12
        )
    np.testing.assert_allclose(matrix_at(opened, current, closed, 1.0), closed, atol=1e-12)
    # A matrix lerp would shrink it half-way (cos 22.5 deg); the arc keeps its size.
    halfway = matrix_at(opened, current, closed, 0.25)
    assert np.linalg.det(halfway[:3, :3]) == pytest.approx(1.0, abs=1e-12)


def test_an_eased_key_stands_still_on_one_side_of_the_frame():
    still, moved = np.eye(4), _turned(0.0, at=(2.0, 0.0, 0.0))
    assert np.array_equal(matrix_at(still, still, moved, 0.3), still)
    np.testing.assert_allclose(matrix_at(still, still, moved, 0.75)[:3, 3], (1.0, 0.0, 0.0))
    # Position Start: the frame is the opening; End: the closing.
    np.testing.assert_allclose(matrix_at(still, still, moved, 0.5, 0.0)[:3, 3], (1.0, 0.0, 0.0))
    np.testing.assert_allclose(matrix_at(still, moved, moved, 0.5, 1.0)[:3, 3], (1.0, 0.0, 0.0))


def test_scale_and_mirroring_are_interpolated_apart_from_the_turn():
    opened = _turned(0.0, scale=(1.0, 2.0, -3.0))  # mirrored
    current = _turned(np.pi / 4, scale=(2.0, 2.0, -3.0))
    closed = _turned(np.pi / 2, scale=(3.0, 2.0, -3.0))
    halfway = matrix_at(opened, current, closed, 0.25)
    np.testing.assert_allclose(halfway, _turned(np.pi / 8, scale=(1.5, 2.0, -3.0)), atol=1e-12)
    np.testing.assert_allclose(matrix_at(opened, current, closed, 1.0), closed, atol=1e-12)


def test_a_view_projection_is_interpolated_element_by_element():
    a, b, c = np.eye(4), 2 * np.eye(4), 4 * np.eye(4)
    np.testing.assert_allclose(matrix_path(a, b, c, 0.25), 1.5 * np.eye(4))
    np.testing.assert_allclose(matrix_path(a, b, c, 0.75), 3.0 * np.eye(4))


def test_the_samples_times_cover_the_shutter_evenly():
    for count in (4, 8, 16, 64):
        times = np.sort([sample_time(k) for k in range(count)])
        assert 0.0 <= times[0] and times[-1] < 1.0
        # No gap wider than about two strata (the golden ratio's three-gap property).
        assert np.diff(np.concatenate([times, [times[0] + 1.0]])).max() < 2.7 / count
