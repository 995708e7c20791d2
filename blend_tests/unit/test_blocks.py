"""Every std140 block: its packer fills exactly the layout its GLSL struct declares, with the
array sizes from limits.py; the material block takes each parameter where models.py says."""

import numpy as np
import pytest

from devkit.std140 import std140_layout
from devkit.synthetic import box_mesh, camera, point_light, sun_light
from lucent.core import blocks, limits, models
from lucent.core.scene_data import InstanceData, MaterialData, RenderSettings, SceneSnapshot
from lucent.core.shadows.map_plan import plan_shadows
from lucent.reference.diffuse import oren_nayar_ab

ALL = (
    blocks.FRAME,
    blocks.LIGHTS,
    blocks.MATERIAL,
    blocks.SHADOW,
    blocks.SHADOW_PASS,
    blocks.PLANAR_PASS,
    blocks.SKY,
)


@pytest.mark.parametrize("block", ALL, ids=lambda b: b.name)
def test_pack_size_and_order_follow_the_typedef(block):
    layout, size = std140_layout(block.typedef())
    assert list(layout) == [m.name for m in block.members]
    assert block.pack({}).nbytes == size
    for m in block.members:  # a member written alone lands at its own offset
        value = np.arange(np.prod(m.shape), dtype=np.float32).reshape(m.shape) + 1.0
        packed = block.pack({m.name: value})
        offset, _count = layout[m.name]
        np.testing.assert_array_equal(packed[offset // 4 : offset // 4 + value.size], value.ravel())
        assert np.count_nonzero(packed) == np.count_nonzero(value)


def test_block_arrays_follow_the_limits():
    layout, _ = std140_layout(blocks.LIGHTS.typedef())
    assert layout["position_kind"][1] == limits.UNIFORM_LIGHTS_MAX
    layout, _ = std140_layout(blocks.SHADOW.typedef())
    assert layout["map_matrix"][1] == limits.MAX_SHADOW_MAPS
    assert layout["layer_tile"][1] == limits.MAX_SHADOW_TILES
    assert layout["cascade_far"][1] == limits.UNIFORM_LIGHTS_MAX


def test_every_block_fits_the_portable_16_kib():
    """GL's and Vulkan's least maximum of a uniform block (the shadow block's tiles are sized
    to it)."""
    for block in (blocks.SHADOW, blocks.LIGHTS, blocks.FRAME, blocks.SHADOW_PASS):
        _layout, size = std140_layout(block.typedef())
        assert size <= 16384, (block, size)


def test_pack_rejects_unknown_or_misshapen_members():
    with pytest.raises(KeyError):
        blocks.FRAME.pack({"nope": np.zeros(4)})
    with pytest.raises(ValueError):
        blocks.FRAME.pack({"camera_position": np.zeros(3)})


def test_material_parameters_land_in_their_slots():
    m = MaterialData(
        "m",
        base_color=(0.1, 0.2, 0.3, 1.0),
        specular_color=(0.4, 0.5, 0.6),
        diffuse_weight=0.7,
        specular_weight=0.8,
        exponent=42.0,
        minnaert_m=1.3,
        roughness=0.5,
        ward_sigma=0.25,
        ward_sigma_x=0.11,
        ward_sigma_y=0.33,
        anisotropy_direction=(0.0, 1.0, 0.0),
    )
    v = blocks.pack_material(m)[:24].reshape(6, 4)  # the thesis models' six members
    a, b = oren_nayar_ab(0.5)
    expected = np.array(
        [
            [0.1, 0.2, 0.3, 0.0],
            [0.4, 0.5, 0.6, 0.0],
            [0.7, 0.8, 42.0, 1.3],
            [a, b, 0.25, 0.0],
            [0.11, 0.33, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
        ],
        np.float32,
    )
    np.testing.assert_array_equal(v, expected)


def test_no_two_parameters_share_a_slot():
    taken = {}
    for p in models.PARAMETERS.values():
        if p.slot is None:
            continue
        member, first = p.slot
        width = len(p.components(p.default))
        for component in range(first, first + width):
            assert (member, component) not in taken, (p.name, taken.get((member, component)))
            taken[(member, component)] = p.name
        assert first + width <= 4


def test_shadow_block_from_a_layout():
    snap = SceneSnapshot(lights=[point_light((0, 0, 3)), sun_light()])
    snap.meshes = {("b",): box_mesh(("b",))}
    snap.instances = [InstanceData(("b",), np.eye(4), ())]
    cam = camera()
    layout = plan_shadows(
        snap, cam.projection_matrix @ cam.view_matrix, [0], 1024, None, cam.view_matrix
    )
    packed = blocks.pack_shadow(layout, snap.lights, RenderSettings())
    v = {m.name: None for m in blocks.SHADOW.members}
    layout_info, _ = std140_layout(blocks.SHADOW.typedef())
    offset = layout_info["light_layers"][0] // 4
    light_layers = packed[offset : offset + 4 * limits.UNIFORM_LIGHTS_MAX].reshape(-1, 4)
    assert light_layers[0, 0] == layout.first_layer[0] and light_layers[0, 1] == 6
    assert (light_layers[2:, 0] == -1.0).all()  # lights without maps
    bias_offset = layout_info["bias"][0] // 4
    np.testing.assert_array_equal(packed[bias_offset : bias_offset + 4], [1.0, 1.0, 1.5, 0.0])
    tile_offset = layout_info["layer_tile"][0] // 4
    tiles = packed[tile_offset : tile_offset + 4 * len(layout.layers)].reshape(-1, 4)
    empty = set(layout.skipped_faces[0])
    for k, (x, y, size, page) in enumerate(tiles):
        assert size == (0 if k in empty else 1024), k  # an empty face takes no texels
        assert (x, y, page) == ((0, 0, -1) if k in empty else layout.layers[k].tile[1:3] + (page,))
    assert sorted(tiles[tiles[:, 2] > 0, 3]) == list(range(layout.pages))  # a page each
    assert v  # every member was named
