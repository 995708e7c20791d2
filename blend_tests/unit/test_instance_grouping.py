"""Instancing (core/surface/instancing.py): draws of one mesh, slot, material and variant are
merged into one instanced draw where the frame allows it, their matrices packed into
InstanceBlocks (blocks.py pack_instances)."""

import numpy as np
import pytest

from devkit import synthetic as syn
from lucent.core import limits
from lucent.core.blocks import INSTANCES, pack_instances
from lucent.core.material_ir import Const
from lucent.core.plan import plan_frame
from lucent.core.scene_data import InstanceData, MaterialData
from lucent.core.variant import SurfaceVariant


def _boxes_snapshot(count, **material):
    snapshot = syn.demo_snapshot([syn.sun_light()], MaterialData(key="Grey", **material))
    snapshot.instances += [
        InstanceData(("box",), syn.translation(0.3 * k - 3.0, -2.0, 0.5), ("Grey",))
        for k in range(count)
    ]
    return snapshot


def test_instances_of_one_mesh_and_material_become_one_draw():
    snapshot = _boxes_snapshot(20)
    draws = plan_frame(snapshot, syn.camera(), syn.settings()).frame.draws
    boxes = [d for d in draws if d.mesh_key == ("box",)]
    assert len(boxes) == 1 and boxes[0].variant.instanced
    seen = [
        d for d in plan_frame(snapshot, syn.camera(), syn.settings(instancing=False)).frame.draws
    ]
    singles = [d for d in seen if d.mesh_key == ("box",)]
    assert sorted(boxes[0].instances) == sorted(d.instance_index for d in singles)
    # Nearest first, as the single draws were; the triangles are all of them.
    assert list(boxes[0].instances) == [d.instance_index for d in singles]
    assert boxes[0].triangle_count == sum(d.triangle_count for d in singles)
    plane = [d for d in draws if d.mesh_key == ("plane",)]
    assert len(plane) == 1 and not plane[0].variant.instanced and plane[0].instances == ()


def test_a_mirrored_instance_is_drawn_apart():
    snapshot = _boxes_snapshot(4)
    snapshot.instances[-1].matrix_world = np.diag([-1.0, 1.0, 1.0, 1.0]) @ syn.translation(
        1.0, -2.0, 0.5
    )
    draws = [d for d in plan_frame(snapshot, syn.camera(), syn.settings()).frame.draws]
    flips = {d.flip_winding: d for d in draws if d.mesh_key == ("box",)}
    assert set(flips) == {False, True} and flips[True].instances == ()


@pytest.mark.parametrize(
    "settings, material",
    [
        ({"outline": object()}, {}),  # outlines tell objects apart by id
        ({"instancing": False}, {}),
        ({}, {"alpha_graph": Const((0.5,)), "alpha_mode": "BLENDED"}),  # sorted per object
        ({}, {"alpha_graph": Const((0.5,)), "alpha_mode": "HASHED"}),  # hashed per object
    ],
)
def test_what_draws_per_object_stays_per_object(settings, material):
    snapshot = _boxes_snapshot(6, **material)
    draws = plan_frame(snapshot, syn.camera(), syn.settings(**settings)).frame.draws
    assert not any(d.variant.instanced or d.instances for d in draws)


def test_the_instanced_variant_reads_its_matrices_from_the_block():
    v = SurfaceVariant(instanced=True)
    assert (5, "InstanceBlock", "instance_block") in v.uniform_blocks()
    assert v.defines()["LUCENT_INSTANCED"] == "1"
    assert SurfaceVariant().instanceable
    assert not SurfaceVariant(geometry_buffer=True).instanceable


def test_instance_blocks_hold_models_and_normal_columns():
    rng = np.random.default_rng(1)
    models = rng.normal(size=(5, 4, 4))
    normals = rng.normal(size=(5, 3, 3))
    packed = pack_instances(models, normals)
    assert packed.size == sum(np.prod(m.shape) for m in INSTANCES.members)
    n = limits.INSTANCES_PER_DRAW
    model = packed[: 16 * n].reshape(n, 16)
    np.testing.assert_allclose(model[2], models[2].T.ravel(), rtol=1e-6)  # column-major
    normal_y = packed[16 * n + 4 * n : 16 * n + 8 * n].reshape(n, 4)
    np.testing.assert_allclose(normal_y[4, :3], normals[4][:, 1], rtol=1e-6)
    assert not model[5:].any()
    with pytest.raises(ValueError, match="instances"):
        pack_instances(np.zeros((n + 1, 4, 4)), np.zeros((n + 1, 3, 3)))
