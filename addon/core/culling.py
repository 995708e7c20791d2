"""View-frustum culling of instances by their transformed bounding boxes (vectorised)."""

import numpy as np

_CORNER_BITS = np.array([[(i >> k) & 1 for k in range(3)] for i in range(8)], dtype=np.float64)


def visible_mask(boxes_min, boxes_max, matrices, view_projection) -> np.ndarray:
    """True for each instance whose box may touch the view volume.

    boxes_*: (n, 3) object-space bounds, matrices: (n, 4, 4) object -> world. A box is culled
    when all 8 corners lie outside the same clip plane (conservative: never culls a visible one).
    """
    n = len(matrices)
    if n == 0:
        return np.zeros(0, dtype=bool)
    clip = clip_corners(boxes_min, boxes_max, matrices, view_projection)
    x, y, z, w = clip[..., 0], clip[..., 1], clip[..., 2], clip[..., 3]
    outside = [x < -w, x > w, y < -w, y > w, z < -w, z > w]
    culled = np.zeros(n, dtype=bool)
    for plane in outside:
        culled |= plane.all(axis=1)
    return ~culled


def clip_corners(boxes_min, boxes_max, matrices, view_projection) -> np.ndarray:
    """(n, 8, 4): the clip-space corners of n object-space boxes placed by their matrices."""
    n = len(matrices)
    lo = np.asarray(boxes_min)[:, None, :]
    hi = np.asarray(boxes_max)[:, None, :]
    corners = lo + (hi - lo) * _CORNER_BITS[None]  # (n, 8, 3)
    corners_h = np.concatenate([corners, np.ones((n, 8, 1))], axis=2)
    mvp = np.asarray(view_projection)[None] @ np.asarray(matrices)  # (n, 4, 4)
    return np.einsum("nij,nkj->nki", mvp, corners_h)


def instances_in_view(snapshot, indices, view_projection) -> np.ndarray:
    """visible_mask of the snapshot's instances `indices` (their meshes' bounds where their
    matrices put them)."""
    instances = [snapshot.instances[i] for i in indices]
    meshes = [snapshot.meshes[i.mesh_key] for i in instances]
    return visible_mask(
        np.array([m.bounds_min for m in meshes]).reshape(-1, 3),
        np.array([m.bounds_max for m in meshes]).reshape(-1, 3),
        np.array([i.matrix_world for i in instances]).reshape(-1, 4, 4),
        view_projection,
    )
