"""The camera as Blender frames it: calc_matrix_camera gives sensor fit, lens shift, clip range,
orthographic scale and pixel aspect exactly as EEVEE and Cycles use them."""

import numpy as np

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
        )
    )
    view = np.array(camera_object.matrix_world.normalized().inverted())
    rect = rect or (0, 0, width, height)
    return CameraData(
        view_matrix=view,
        projection_matrix=crop_projection(projection, rect, width, height),
        width=rect[2],
        height=rect[3],
        is_orthographic=camera_object.data.type == "ORTHO",
    )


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
