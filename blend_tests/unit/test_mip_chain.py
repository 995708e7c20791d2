"""Mip atlases (core/mip_chain.py) and the texture budget (core/texture_budget.py): the
layout the shader reads back from the atlas size, levels as Cycles' samples average them
(the filtered, decoded lookup over the footprint), 8-bit level 0 unchanged, and the largest images losing levels first past the budget."""

import numpy as np

from lucent.core.mip_chain import (
    atlas_shape,
    level_count,
    level_origin,
    mip_levels,
    texture_atlas,
)
from lucent.core.scene_data import TextureData
from lucent.core.texture_budget import atlas_bytes, plan_texture_levels
from lucent.reference.texture_sampling import srgb_to_linear, texture_linear_repeat


def test_the_layout_is_recovered_from_the_atlas_size():
    for width in range(1, 3000):
        _h, atlas_width = atlas_shape(width, 7)
        assert (2 * atlas_width + 1) // 3 == width  # mip_base_size in the shader
    assert level_count(37, 23) == 5 and level_count(40, 5) == 3 and level_count(1, 9) == 1
    # Levels 1.. stack in the column right of level 0, within its height.
    w, h = 64, 16
    bottom = level_origin(w, h, level_count(w, h) - 1)[1] + (h >> (level_count(w, h) - 1))
    assert bottom <= h


def _footprint_mean(image, i, j, decode):
    """The mean of the bilinear lookup (the twin) over level-1 texel (i, j)'s 4 x 4 quarter
    points: what Cycles' samples average there."""
    height, width = image.shape[:2]
    q = (np.arange(4) + 0.5) / 2.0  # quarter points across two texels
    x, y = np.meshgrid((2 * i + q) / width, (2 * j + q) / height)
    uv = np.stack([x.ravel(), y.ravel()], axis=1)
    return texture_linear_repeat(image, uv, decode_srgb=decode).mean(axis=0)


def test_level_1_is_the_mean_of_the_lookup_and_further_levels_box_means():
    """(float32 levels: within 1e-6 of the float64 twin's lookups.)"""
    rng = np.random.default_rng(5)
    image = rng.uniform(0, 1, (8, 12, 4))
    levels = mip_levels(image)
    np.testing.assert_allclose(levels[1][1, 2], _footprint_mean(image, 2, 1, False), atol=1e-6)
    np.testing.assert_allclose(levels[1][0, 0], _footprint_mean(image, 0, 0, False), atol=1e-6)
    np.testing.assert_allclose(levels[2][0, 1], levels[1][0:2, 2:4].mean(axis=(0, 1)), atol=1e-6)
    codes = rng.integers(0, 256, (8, 12, 4), dtype=np.uint8)
    srgb = mip_levels(codes, srgb=True)
    expected = _footprint_mean(codes / 255.0, 2, 1, True)
    np.testing.assert_allclose(srgb_to_linear(srgb[1])[1, 2, :3], expected[:3], atol=1e-6)
    np.testing.assert_allclose(srgb[1][1, 2, 3], expected[3], atol=1e-6)  # alpha: linear


def test_an_8bit_atlas_keeps_level_0_codes():
    rng = np.random.default_rng(6)
    texels = rng.integers(0, 256, (9, 14, 4), dtype=np.uint8)
    atlas = texture_atlas(texels8=texels, srgb=True)
    assert atlas.dtype == np.uint8 and atlas.shape[:2] == atlas_shape(14, 9)
    np.testing.assert_array_equal(atlas[:9, :14], texels)


def _texture(key, size, float_=False):
    data = np.zeros((size, size, 4), np.float32 if float_ else np.uint8)
    return TextureData(key=key, pixels=data) if float_ else TextureData(key=key, texels8=data)


def test_past_the_budget_the_largest_image_loses_levels_first():
    big, small = _texture("big", 1024, float_=True), _texture("small", 256)
    assert atlas_bytes(big) == 1024 * 1536 * 16
    drops, total, warnings = plan_texture_levels([big, small], 2**30)
    assert drops == {"big": 0, "small": 0} and not warnings
    drops, total, warnings = plan_texture_levels([big, small], 8 * 2**20)
    assert drops["big"] == 1 and drops["small"] == 0 and total <= 8 * 2**20  # 24 -> 6 MiB
    assert len(warnings) == 1 and "1 image(s)" in warnings[0]
