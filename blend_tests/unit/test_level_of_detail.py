"""Levels of detail (core/level_of_detail.py): the screen share of a bounding sphere and
which instances swap to their lower-detail mesh."""

from dataclasses import replace

import numpy as np
import pytest

from devkit import synthetic as syn
from lucent.core.level_of_detail import LevelsOfDetail, lower_detail, screen_shares
from lucent.core.scene_data import InstanceData


def _snapshot(distances, screen_size=0.1):
    """Unit boxes at `distances` along the camera's axis, each with a lower detail."""
    snap = syn.demo_snapshot()
    snap.meshes = {("box",): syn.box_mesh(("box",)), ("low",): syn.box_mesh(("low",))}
    snap.instances = [
        InstanceData(("box",), syn.translation(0.0, d, 0.0), ("Grey",), lod=(("low",), screen_size))
        for d in distances
    ]
    return snap


def _camera(**kw):
    return syn.camera(width=200, height=100, eye=(0.0, 0.0, 0.0), target=(0.0, 1.0, 0.0), **kw)


def test_the_share_is_the_spheres_diameter_over_the_frames_height():
    camera = _camera()
    shares = screen_shares(_snapshot([5.0, 10.0, 0.5]), [0, 1, 2], camera)
    radius = 0.5 * np.sqrt(3.0)  # a unit box's bounding sphere
    p11 = camera.projection_matrix[1, 1]  # 1 / tan(half the vertical field of view)
    # At depth d the frame's height spans 2 d / p11: the diameter over it.
    assert shares[0] == pytest.approx(2.0 * radius / (2.0 * 5.0 / p11))
    assert shares[1] == pytest.approx(shares[0] / 2.0)
    assert shares[2] == np.inf  # the sphere reaches the camera's plane: full detail


def test_instances_below_their_screen_size_swap():
    snap = _snapshot([2.0, 40.0, 80.0], screen_size=0.05)
    assert lower_detail(snap, _camera()) == (1, 2)
    snap.instances[1] = replace(snap.instances[1], lod=())  # no lower detail: kept
    assert lower_detail(snap, _camera()) == (2,)


def test_a_tile_chooses_as_its_frame_does():
    snap = _snapshot([2.0, 40.0, 80.0], screen_size=0.05)
    whole = _camera()
    crop = np.diag([4.0, 4.0, 1.0, 1.0])  # a quarter of the frame, zoomed
    tile = replace(
        whole,
        projection_matrix=crop @ whole.projection_matrix,
        frame_projection=whole.projection_matrix,
    )
    assert lower_detail(snap, tile) == lower_detail(snap, whole)


def test_the_swapped_snapshot_is_a_copy_kept_while_nothing_changes():
    snap = _snapshot([2.0, 40.0], screen_size=0.05)
    levels = LevelsOfDetail()
    drawn = levels.apply(snap, _camera())
    assert [i.mesh_key for i in drawn.instances] == [("box",), ("low",)]
    assert [i.mesh_key for i in snap.instances] == [("box",), ("box",)]  # the source unchanged
    assert levels.apply(snap, _camera()) is drawn and levels.swapped == 1
    near = syn.camera(width=200, height=100, eye=(0.0, 35.0, 0.0), target=(0.0, 40.0, 0.0))
    assert levels.apply(snap, near) is snap and levels.swapped == 0
