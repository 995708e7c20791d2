"""The camera as Blender frames it: calc_matrix_camera gives sensor fit, lens shift, clip range,
orthographic scale and pixel aspect exactly as EEVEE and Cycles use them."""

import numpy as np

from ..core.camera_lens import lens_from_dof
from ..core.errors import LucentError
from ..core.scene_data import CameraData


def render_size(render) -> tuple[int, int]:
    scale = render.resolution_percentage / 100.0
    return int(render.resolution_x * scale), int(render.resolution_y * scale)


def border_rect(render, width, height) -> tuple[int, int, int, int]:
    """(x, y, w, h) of the pixels to render; Blender truncates border * size to integers."""
    if not render.use_border:
        return 0, 0, width, height
    x0, x1 = int(render.border_min_x * width), int(render.border_max_x * width)
    y0, y1 = int(render.border_min_y * height), int(render.border_max_y * height)
    return x0, y0, max(x1 - x0, 1), max(y1 - y0, 1)


def crop_projection(projection, rect, width, height) -> np.ndarray:
    """Restrict a projection to the sub-window `rect` of a width x height image."""
    x, y, w, h = rect
    crop = np.eye(4)
    crop[0, 0], crop[1, 1] = width / w, height / h
    crop[0, 3] = (width - 2.0 * x - w) / w
    crop[1, 3] = (height - 2.0 * y - h) / h
    return crop @ projection


def camera_from_object(depsgraph, camera_object, width, height, rect=None) -> CameraData:
    if camera_object is None:
        raise LucentError("the scene has no active camera")
    render = depsgraph.scene.render
    projection = np.array(
        camera_object.calc_matrix_camera(
            depsgraph,
            x=width,
            y=height,
            scale_x=render.pixel_aspect_x,
            scale_y=render.pixel_aspect_y,
        ),
        dtype=np.float64,  # as the cropped one: a tile's plan and its frame's alike, to the bit
    )
    view = np.array(camera_object.matrix_world.normalized().inverted())
    rect = rect or (0, 0, width, height)
    whole = tuple(rect) == (0, 0, width, height)  # not a part (a border, a tile) of the frame
    return CameraData(
        view_matrix=view,
        projection_matrix=crop_projection(projection, rect, width, height),
        width=rect[2],
        height=rect[3],
        is_orthographic=camera_object.data.type == "ORTHO",
        lens=camera_lens(camera_object),
        frame_projection=None if whole else projection,
        pixel_origin=(int(rect[0]), int(rect[1])),
        frame_size=(int(width), int(height)),
    )


def camera_lens(camera_object):
    """The camera's depth of field (Object Data > Depth of Field), as Cycles reads it."""
    data = camera_object.data
    dof = getattr(data, "dof", None)
    if dof is None or not dof.use_dof or data.type == "PANO":
        return None
    return lens_from_dof(dof, data.lens, data.type == "ORTHO", focus_distance(camera_object))


def focus_distance(camera_object) -> float:
    """Cycles' blender_camera_focal_distance: the Focus Object's (or its Focus Bone's) distance
    along the view axis, else the Focus Distance."""
    dof = camera_object.data.dof
    target = dof.focus_object
    if target is None:
        return float(dof.focus_distance)
    matrix = target.matrix_world
    point = matrix.translation
    bone = getattr(dof, "focus_subtarget", "")
    if bone and target.pose is not None and bone in target.pose.bones:
        point = matrix @ target.pose.bones[bone].head
    camera = camera_object.matrix_world.normalized()
    view_axis = -np.array(camera.col[2][:3])
    return abs(float(np.dot(view_axis, np.array(point - camera.translation))))


def camera_from_view(view_matrix, window_matrix, width, height) -> CameraData:
    """The viewport's camera, from a region's view and window matrices."""
    projection = np.array(window_matrix)
    return CameraData(
        view_matrix=np.array(view_matrix),
        projection_matrix=projection,
        width=int(width),
        height=int(height),
        is_orthographic=bool(projection[3, 3] == 1.0),
    )
