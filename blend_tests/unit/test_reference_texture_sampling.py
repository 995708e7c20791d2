"""The texture sampling twin (lucent.reference.texture_sampling) against closed forms: texel
centres, bilinear ramps, the seamless tile border, periodicity. No bpy, no GPU
(blend_tests/render/test_twin_texture_sampling.py compares it with the GPU)."""

import numpy as np

from lucent.reference.texture_sampling import texture_linear_repeat


def test_texture_linear_repeat_twin_closed_forms():
    rng = np.random.default_rng(13)
    w, h = 7, 5
    pixels = rng.uniform(size=(h, w, 4))
    # Texel centres give the texel itself, in every tile.
    x, y = np.meshgrid(np.arange(w), np.arange(h))
    for tile in ((0, 0), (-1, 2), (3, -4)):
        uv = np.stack([(x + 0.5) / w + tile[0], (y + 0.5) / h + tile[1]], -1)
        np.testing.assert_allclose(texture_linear_repeat(pixels, uv), pixels, atol=1e-12)
    # A bilinear ramp a + b x + c y is reproduced exactly between texel centres.
    ramp = 0.2 + 0.03 * x + 0.05 * y
    ramp_px = np.repeat(ramp[:, :, None], 4, axis=2)
    st = np.stack([rng.uniform(0, w - 1, 1000), rng.uniform(0, h - 1, 1000)], -1)
    uv = (st + 0.5) / [w, h]
    got = texture_linear_repeat(ramp_px, uv)[:, 0]
    np.testing.assert_allclose(got, 0.2 + 0.03 * st[:, 0] + 0.05 * st[:, 1], atol=1e-12)
    # Across the tile border it blends the last and first texels (no seam, no clamp).
    u = np.array([[0.0, 0.5 / h]])  # halfway between texel w-1 and texel 0 of row 0
    np.testing.assert_allclose(
        texture_linear_repeat(pixels, u)[0], 0.5 * (pixels[0, 0] + pixels[0, w - 1]), atol=1e-12
    )
    # Periodic with period 1 in u and v.
    uv = rng.uniform(-3, 3, (500, 2))
    np.testing.assert_allclose(
        texture_linear_repeat(pixels, uv), texture_linear_repeat(pixels, uv + [2, -3]), atol=1e-9
    )
    assert np.allclose(texture_linear_repeat(np.full((1, 1, 4), 0.3), uv), 0.3)


def test_srgb_decode_closed_form():
    from lucent.reference.texture_sampling import srgb_to_linear

    c = np.array([[0.0, 0.04045, 0.5, 0.8], [1.0, 0.2, 0.04, 0.3]])
    out = srgb_to_linear(c)
    np.testing.assert_allclose(out[0, :3], [0.0, 0.04045 / 12.92, ((0.555) / 1.055) ** 2.4])
    assert out[1, 0] == 1.0 and out[0, 3] == 0.8 and out[1, 3] == 0.3  # alpha unchanged
    assert np.all(np.diff(srgb_to_linear(np.linspace(0, 1, 1000)[:, None].repeat(4, 1))[:, 0]) > 0)
