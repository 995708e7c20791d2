"""Levels of detail (issue 12 point 3's hook; Object > Lucent Level of Detail): an object
that names a lower-detail mesh is drawn with it, in the camera's view and in the shadow maps
alike, where its bounding sphere spans less than its screen size (a share of the frame's
height). Chosen once a frame from the whole frame's projection, so the tiles of a big frame
agree; pure NumPy over the instances that have one."""

from dataclasses import replace

import numpy as np


def screen_shares(snapshot, indices, camera) -> np.ndarray:
    """The share of the frame's height each instance's bounding sphere spans (inf where the
    sphere reaches the camera's plane)."""
    if not len(indices):
        return np.zeros(0)
    instances = [snapshot.instances[i] for i in indices]
    lo = np.array([snapshot.meshes[i.mesh_key].bounds_min for i in instances], np.float64)
    hi = np.array([snapshot.meshes[i.mesh_key].bounds_max for i in instances], np.float64)
    matrices = np.array([i.matrix_world for i in instances], np.float64)
    centres = np.einsum("nij,nj->ni", matrices[:, :3, :3], 0.5 * (lo + hi)) + matrices[:, :3, 3]
    scale = np.linalg.norm(matrices[:, :3, :3], axis=1).max(axis=1)  # the longest axis
    radii = 0.5 * np.linalg.norm(hi - lo, axis=1) * scale
    p11 = abs(float(camera.whole_frame_projection[1, 1]))
    if camera.is_orthographic:
        return radii * p11
    view = np.asarray(camera.view_matrix, np.float64)
    depth = -(centres @ view[:3, :3].T + view[:3, 3])[:, 2]
    with np.errstate(divide="ignore"):
        return np.where(depth > radii, radii * p11 / np.maximum(depth, 1e-12), np.inf)


def lower_detail(snapshot, camera) -> tuple:
    """The indices of the instances drawn with their lower-detail mesh this frame."""
    indices = [k for k, inst in enumerate(snapshot.instances) if inst.lod]
    shares = screen_shares(snapshot, indices, camera)
    return tuple(
        k for k, share in zip(indices, shares, strict=True) if share < snapshot.instances[k].lod[1]
    )


class LevelsOfDetail:
    """The frame's snapshot with the chosen instances' meshes swapped, kept while the same
    snapshot asks for the same swaps (its derived caches and the world's sun copy stay)."""

    def __init__(self):
        self._kept = None  # (source snapshot, swapped indices, the snapshot drawn)
        self.swapped = 0

    def apply(self, snapshot, camera):
        swaps = lower_detail(snapshot, camera)
        self.swapped = len(swaps)
        if not swaps:
            return snapshot
        if self._kept is not None and self._kept[0] is snapshot and self._kept[1] == swaps:
            return self._kept[2]
        instances = list(snapshot.instances)
        for k in swaps:
            instances[k] = replace(instances[k], mesh_key=instances[k].lod[0])
        drawn = snapshot.replace(instances=instances)
        self._kept = (snapshot, swaps, drawn)
        return drawn
