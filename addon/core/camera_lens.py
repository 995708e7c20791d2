"""The camera's lens (issue 11, point 2; thesis 7.3): depth of field as Cycles' thin lens
renders it, by accumulation. Each render sample sees the scene from another point of the
aperture, its frustum sheared so that the plane in focus keeps its place on the screen; the
samples' average is the thin lens's image (exact as the samples grow: the reference a
gathering filter is measured against). Pure NumPy.

Blender's settings, as Cycles reads them (intern/cycles/blender/camera.cpp): the aperture's
radius is lens / (2 f-stop) (the focal length in metres; 1 / (2 f-stop) for an orthographic
camera), the focus distance the camera's Focus Distance or its Focus Object's distance along
the view axis; an aperture of Blades >= 3 is that regular polygon turned by Rotation
(kernel regular_polygon_sample), the disc's x divided by Ratio (anamorphic bokeh)."""

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LensData:
    aperture_radius: float  # world units (camera space)
    focus_distance: float  # along the view axis, world units
    blades: int = 0  # 0 (or < 3): a disc
    rotation: float = 0.0  # radians
    ratio: float = 1.0  # anamorphic: x / ratio


def lens_from_dof(dof, lens_mm: float, orthographic: bool, focus_distance: float):
    """A LensData from a camera's `dof` settings, or None where it draws none (off, or an
    aperture of zero size)."""
    if not dof.use_dof:
        return None
    fstop = max(float(dof.aperture_fstop), 1e-5)
    radius = 1.0 / (2.0 * fstop) if orthographic else lens_mm * 1e-3 / (2.0 * fstop)
    if radius <= 0.0:
        return None
    return LensData(
        aperture_radius=radius,
        focus_distance=max(float(focus_distance), 1e-5),  # Cycles' floor
        blades=int(dof.aperture_blades) if dof.aperture_blades >= 3 else 0,
        rotation=float(dof.aperture_rotation),
        ratio=float(dof.aperture_ratio),
    )


def _radical_inverse_2(k: int) -> float:
    """Van der Corput in base 2: the second coordinate of the Hammersley set."""
    out, f = 0.0, 0.5
    while k:
        out += f * (k & 1)
        k >>= 1
        f *= 0.5
    return out


def aperture_unit_points(count: int) -> np.ndarray:
    """(count, 2) stratified points of [0, 1)^2 (the Hammersley set, turned by a fixed offset
    so that they do not line up with the pixel jitter's)."""
    u = (np.arange(count) + 0.5) / count
    v = np.array([_radical_inverse_2(k) for k in range(count)])
    return np.mod(np.stack([u, v + 0.5 / max(count, 1)], axis=1) + (0.0, 0.318), 1.0)


def aperture_offsets(lens: LensData, count: int) -> np.ndarray:
    """(count, 2) camera-space points of the aperture, one a render sample: Cycles'
    camera_sample_aperture (the uniform disc by the concentric map, or regular_polygon_sample)
    of stratified points, x divided by the Ratio, times the radius. Their mean is the lens's
    centre, so nothing out of focus moves: the disc's points come in opposite pairs (one
    sample: the centre; an odd count adds it), a polygon's (not symmetric through its centre
    for an odd count of blades) are moved by minus their mean, at most a few % of the radius
    past its edge at 8 samples, none as they grow."""
    count = max(int(count), 1)
    if lens.blades >= 3:
        points = regular_polygon_sample(lens.blades, lens.rotation, aperture_unit_points(count))
        points -= points.mean(axis=0)
    else:
        half = concentric_disc(aperture_unit_points(count // 2)) if count >= 2 else np.zeros((0, 2))
        centre = np.zeros((count % 2, 2))
        points = np.concatenate([centre, half, -half])
    points[:, 0] /= lens.ratio
    return points * lens.aperture_radius


def concentric_disc(rand) -> np.ndarray:
    """Shirley and Chiu's concentric map of [0, 1)^2 onto the unit disc (uniform)."""
    a = 2.0 * np.asarray(rand, np.float64) - 1.0
    x, y = a[:, 0], a[:, 1]
    first = np.abs(x) > np.abs(y)
    r = np.where(first, x, y)
    safe_x, safe_y = np.where(x == 0.0, 1.0, x), np.where(y == 0.0, 1.0, y)
    phi = np.where(first, (math.pi / 4) * y / safe_x, (math.pi / 2) - (math.pi / 4) * x / safe_y)
    return np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1)


def regular_polygon_sample(corners: int, rotation: float, rand) -> np.ndarray:
    """Cycles' regular_polygon_sample: a uniform point of the regular polygon with `corners`
    corners on the unit circle, turned by `rotation`."""
    rand = np.asarray(rand, np.float64)
    u, v = rand[:, 0] * corners, rand[:, 1]
    corner = np.floor(u)
    u = np.sqrt(u - corner)
    v = v * u
    u = 1.0 - u
    angle = math.pi / corners
    px, py = (u + v) * math.cos(angle), (u - v) * math.sin(angle)
    turn = rotation + corner * 2.0 * angle
    c, s = np.cos(turn), np.sin(turn)
    return np.stack([c * px - s * py, s * px + c * py], axis=1)


def lens_view_projection(view, projection, offset, focus_distance):
    """(view, projection) of the camera moved to `offset` (x, y) on its lens, its frustum
    sheared so that the plane `focus_distance` ahead stays where it was on the screen: a
    camera-space point p is seen as p - o + o (-z / d), which is p itself at z = -d."""
    ox, oy = float(offset[0]), float(offset[1])
    move = np.eye(4)
    move[0, 3], move[1, 3] = -ox, -oy
    shear = np.eye(4)
    shear[0, 2], shear[1, 2] = -ox / focus_distance, -oy / focus_distance
    return move @ np.asarray(view, np.float64), np.asarray(projection, np.float64) @ shear


def circle_of_confusion_px(lens: LensData, depth, projection, width: int):
    """The radius in pixels of the disc a point `depth` ahead of a perspective camera spreads
    over (the aperture's radius across the screen): R |1/z - 1/d| times the projection's
    focal length in pixels (Blender's CoC, EEVEE's and Cycles', for a thin lens)."""
    focal_px = 0.5 * width * float(projection[0, 0])
    z = np.asarray(depth, np.float64)
    return lens.aperture_radius * np.abs(1.0 / z - 1.0 / lens.focus_distance) * focal_px
