"""Where things are at a time of the shutter, from where they are at its opening, at the frame
and at its closing (post_options.MotionVelocity, motion blur by reconstruction): piecewise
between those three, as Cycles' default motion steps are (the frame's time and one step to
each side; an eased key stands still on one side of the frame), each piece with translation
and scale linear and rotation along the shortest arc (quaternions), as Cycles interpolates its
decomposed transforms. Pure NumPy."""

import numpy as np

# The golden ratio's fraction: the samples' times (0.5 + k phi mod 1) cover the shutter evenly
# for any count and are not in the order of the AA pattern's offsets (no time tied to a
# sub-pixel position).
GOLDEN_FRACTION = 0.6180339887498949


def sample_time(sample: int) -> float:
    """The shutter time (0 the opening, 1 the closing) of the frame's AA sample `sample`."""
    return (0.5 + sample * GOLDEN_FRACTION) % 1.0


def _rotation_scale(linear):
    """(rotation, stretch) of a 3 x 3 matrix of positive determinant by the polar
    decomposition (linear = R S)."""
    u, sigma, vt = np.linalg.svd(linear)
    return u @ vt, vt.T @ np.diag(sigma) @ vt


def _quaternion(rotation):
    """(w, x, y, z) of a rotation matrix (Shepperd's method: the largest diagonal term)."""
    m = rotation
    trace = np.trace(m)
    candidates = np.array([trace, m[0, 0], m[1, 1], m[2, 2]])
    k = int(np.argmax(candidates))
    if k == 0:
        w = 0.5 * np.sqrt(max(1.0 + trace, 0.0))
        q = np.array([w, m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / (4 * w)
        q[0] = w
    else:
        i, j, n = k - 1, k % 3, (k + 1) % 3
        s = 2.0 * np.sqrt(max(1.0 + m[i, i] - m[j, j] - m[n, n], 0.0))
        q = np.zeros(4)
        q[0] = (m[n, j] - m[j, n]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (m[j, i] + m[i, j]) / s
        q[1 + n] = (m[n, i] + m[i, n]) / s
    return q / np.linalg.norm(q)


def _rotation(q):
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _slerp(q0, q1, t):
    dot = float(np.dot(q0, q1))
    if dot < 0.0:  # the shorter way round
        q1, dot = -q1, -dot
    if dot > 0.9995:  # nearly the same: linear, renormalised
        q = q0 + t * (q1 - q0)
        return q / np.linalg.norm(q)
    angle = np.arccos(dot)
    return (np.sin((1 - t) * angle) * q0 + np.sin(t * angle) * q1) / np.sin(angle)


def _piece(opened, current, closed, t: float, frame_time: float) -> tuple:
    """(from, to, share of the way) of shutter time `t` (0 the opening, 1 the closing) on the
    path through `current` at the frame's `frame_time`."""
    if t <= frame_time:
        return opened, current, (t / frame_time if frame_time > 0.0 else 1.0)
    return current, closed, ((t - frame_time) / (1.0 - frame_time) if frame_time < 1.0 else 0.0)


def matrix_at(opened, current, closed, t: float, frame_time: float = 0.5) -> np.ndarray:
    """The world matrix at shutter time `t` (0 the opening, 1 the closing), through `current`
    at the frame's `frame_time`."""
    return _between(*_piece(opened, current, closed, t, frame_time))


# A mirrored matrix is a positive one times this reflection (its own z flipped), so that
# two mirrored ones split the same way (a polar decomposition would put the reflection on
# whichever axis is shortest, and the turn between two such splits is not the object's).
MIRROR = np.diag([1.0, 1.0, -1.0])


def _between(a, b, t: float) -> np.ndarray:
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if np.array_equal(a, b):
        return a
    out = np.eye(4)
    out[:3, 3] = (1 - t) * a[:3, 3] + t * b[:3, 3]
    la, lb = a[:3, :3], b[:3, :3]
    det_a, det_b = np.linalg.det(la), np.linalg.det(lb)
    if det_a * det_b <= 0.0:  # mirrored on one side only, or flat: no turn to follow
        out[:3, :3] = (1 - t) * la + t * lb
        return out
    mirror = MIRROR if det_a < 0.0 else np.eye(3)
    r0, s0 = _rotation_scale(la @ mirror)
    r1, s1 = _rotation_scale(lb @ mirror)
    turn = _rotation(_slerp(_quaternion(r0), _quaternion(r1), t))
    out[:3, :3] = turn @ ((1 - t) * s0 + t * s1) @ mirror
    return out


def matrix_path(opened, current, closed, t: float, frame_time: float = 0.5) -> np.ndarray:
    """A matrix that is no rigid motion (the camera's view-projection) at shutter time `t`,
    element by element along the same three points."""
    a, b, share = _piece(opened, current, closed, t, frame_time)
    return (1 - share) * np.asarray(a, np.float64) + share * np.asarray(b, np.float64)
