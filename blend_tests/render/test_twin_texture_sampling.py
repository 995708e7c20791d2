"""shaders/common/texture_sampling.glsl on the GPU against its float64 twin
(lucent.reference.texture_sampling): texture_linear_repeat over several textures, texel
centres and edges, tile borders and negative uv.

Tolerance and method: see devkit/twin_checks.py. The twin against closed forms:
blend_tests/unit/test_reference_texture_sampling.py.
"""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32
from lucent.core.material_ir import EXTENSIONS
from lucent.core.mip_chain import texture_atlas
from lucent.core.variant import SURFACE_FRAGMENT_LIBRARY
from lucent.reference.texture_sampling import (
    texture_linear_repeat,
    texture_lod_linear_repeat,
    texture_sample,
    unassociate_alpha,
)

LIB = SURFACE_FRAGMENT_LIBRARY


def _textures():
    rng = np.random.default_rng(11)
    checker = (np.indices((64, 64)).sum(axis=0) // 8 % 2).astype(float)
    return {
        "random_37x23": rng.uniform(0.0, 1.0, (23, 37, 4)),
        "constant_1x1": np.full((1, 1, 4), 0.625),
        "random_2x3": rng.uniform(0.0, 4.0, (3, 2, 4)),
        "checker_64": np.repeat(checker[:, :, None], 4, axis=2) * [1.0, 0.5, 0.25, 1.0],
    }


def _uv_sweep(rng, width, height):
    """Random uv over several tiles (negative included), exact texel centres and edges,
    tile borders."""
    uv = [rng.uniform(-2.5, 3.5, (10000, 2))]
    i, j = np.meshgrid(np.arange(-width, 2 * width), np.arange(-height, 2 * height))
    for shift in (0.5, 0.0):  # texel centres, texel edges
        uv.append(np.stack([(i.ravel() + shift) / width, (j.ravel() + shift) / height], 1))
    border = np.array([-2.0, -1.0, -1e-7, 0.0, 1e-7, 1.0, 1.0 - 1e-7, 2.0, 3.0])
    uv.append(np.stack(np.meshgrid(border, border), -1).reshape(-1, 2))
    return f32(np.concatenate(uv))


def test_texture_linear_repeat_gpu_matches_twin():
    rng = np.random.default_rng(12)
    textures = {name: f32(p) for name, p in _textures().items()}
    uvs = {name: _uv_sweep(rng, p.shape[1], p.shape[0]) for name, p in textures.items()}
    out = run_on_gpu(
        lambda: {
            name: probe(
                LIB,
                "result = texture_linear_repeat(image, uv.xy);",
                {"uv": uvs[name]},
                textures={"image": pixels},
            )
            for name, pixels in textures.items()
        }
    )
    for name, pixels in textures.items():
        twin = texture_linear_repeat(pixels, uvs[name])
        assert_matches(f"texture_linear_repeat {name}", out[name], twin)
        assert np.all(out[name] >= 0.0)


def _lookup(body, uv, pixels):
    """`body` on the GPU at each uv, with `pixels` as the texture `image`."""
    return run_on_gpu(lambda: probe(LIB, body, {"uv": uv}, textures={"image": pixels}))


def test_srgb_texels_are_decoded_after_filtering():
    """srgb_to_linear of texture_linear_repeat (what a graph's 8-bit sRGB lookup is): every
    8-bit code decoded exactly (the twin's IEC 61966-2-1), after filtering, as Cycles decodes
    an sRGB byte image."""
    codes = np.arange(256, dtype=np.float64) / 255.0
    ramp = np.stack([codes, codes[::-1], codes, np.full(256, 0.5)], axis=1)[None]  # 256 x 1
    rng = np.random.default_rng(13)
    uv = f32(
        np.concatenate(
            [
                np.stack([(np.arange(256) + 0.5) / 256, np.full(256, 0.5)], 1),
                rng.uniform(-1.0, 2.0, (4000, 2)),
            ]
        )
    )
    pixels = f32(ramp)
    out = _lookup("result = srgb_to_linear(texture_linear_repeat(image, uv.xy));", uv, pixels)
    twin = texture_linear_repeat(pixels, uv, decode_srgb=True)
    assert_matches("texture_linear_repeat sRGB", out, twin)
    # At texel centres the value is the decoded code itself; alpha is not decoded.
    np.testing.assert_allclose(out[:256, 3], 0.5)


def test_premultiplied_texels_are_unassociated_after_filtering():
    """unassociate_alpha on filtered premultiplied texels (alpha 0, 1 and between)."""
    rng = np.random.default_rng(14)
    pixels = rng.uniform(0.0, 1.0, (5, 7, 4))
    pixels[0, :, 3], pixels[1, :, 3] = 0.0, 1.0
    pixels[..., :3] *= pixels[..., 3:]
    pixels = f32(pixels)
    uv = f32(rng.uniform(-1.0, 2.0, (6000, 2)))
    out = _lookup("result = unassociate_alpha(texture_linear_repeat(image, uv.xy));", uv, pixels)
    twin = unassociate_alpha(texture_linear_repeat(pixels, uv))
    assert_matches("unassociate_alpha", out, twin)


def test_mip_atlas_lookups_match_their_twin():
    """texture_lod_linear_repeat on mip atlases (core/mip_chain.py) of odd, wide and square
    images, at levels of detail between and past the levels, against its float64 twin."""
    rng = np.random.default_rng(15)
    images = {
        "37x23": rng.uniform(0.0, 1.0, (23, 37, 4)),
        "64x64": rng.uniform(0.0, 1.0, (64, 64, 4)),
        "40x5": rng.uniform(0.0, 2.0, (5, 40, 4)),
    }
    n = 8000
    x = {"uv": f32(np.column_stack([rng.uniform(-1.5, 2.5, (n, 2)), rng.uniform(-1, 7, n)]))}
    atlases = {name: f32(texture_atlas(pixels=f32(img))) for name, img in images.items()}
    out = run_on_gpu(
        lambda: {
            name: probe(
                LIB,
                "result = texture_lod_linear_repeat(image, uv.xy, uv.z);",
                x,
                textures={"image": atlas},
            )
            for name, atlas in atlases.items()
        }
    )
    uv = x["uv"].astype(np.float64)
    for name, atlas in atlases.items():
        twin = texture_lod_linear_repeat(atlas, uv[:, :2], uv[:, 2])
        assert_matches(f"mip atlas {name}", out[name], twin)


def test_interpolations_and_extensions_match_their_twin():
    """Linear, Closest and Cubic under Repeat, Extend, Clip and Mirror on an odd-sized image,
    uv over several tiles (negative included), against the float64 twin."""
    rng = np.random.default_rng(16)
    pixels = f32(rng.uniform(0.0, 1.0, (7, 11, 4)))
    uv = f32(rng.uniform(-1.5, 2.5, (6000, 2)))
    functions = {"Linear": "linear", "Closest": "closest", "Cubic": "cubic"}
    bodies = {
        (interp, ext): f"result = texture_rect_{fn}(image, uv.xy, ivec2(0), "
        f"textureSize(image, 0), {k});"
        for interp, fn in functions.items()
        for k, ext in enumerate(EXTENSIONS)
    }
    out = run_on_gpu(
        lambda: {
            key: probe(LIB, body, {"uv": uv}, textures={"image": pixels})
            for key, body in bodies.items()
        }
    )
    for (interp, ext), got in out.items():
        assert_matches(f"{interp} {ext}", got, texture_sample(pixels, uv, interp, ext))
