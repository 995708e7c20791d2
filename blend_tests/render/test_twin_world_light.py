"""The world-light GLSL (shaders/lighting/world_light.glsl, common/texture_sampling.glsl's
equirectangular mapping, surface/nodes.glsl's Environment Texture projections) on the GPU
against its float64 twin (addon/reference/world_light.py): the mappings, the bilinear and
trilinear lat-long lookups (u wrapping, v stopping at the poles) and the lobe's radiance by
filtered importance sampling, at grazing views, roughness 0 and 1 and the poles."""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32, unit
from lucent.core.mip_chain import box_levels, pack_atlas
from lucent.reference import nodes as node_twin
from lucent.reference import world_light as twin

LIB = (
    "guards.glsl",
    "lights.glsl",
    "texture_sampling.glsl",
    "ggx_sampling.glsl",
    "world_light.glsl",
)
NODE_LIB = ("guards.glsl", "texture_sampling.glsl", "nodes.glsl")


def _directions(n, seed):
    rng = np.random.default_rng(seed)
    d = unit(rng.normal(size=(n, 3)))
    d[:8] = [
        [0, 0, 1],
        [0, 0, -1],
        [1, 0, 0],
        [-1, 0, 0],
        [0, 1, 0],
        [0, -1, 0],
        [1e-4, 0, 1],
        [0, 1e-4, -1],
    ]
    return unit(d)


def _map(width, height, seed):
    """A smooth world with a bright spot (so the mip levels and the lobe's weights matter)."""
    rng = np.random.default_rng(seed)
    dirs = twin.texel_directions(width, height)
    spot = np.exp(40.0 * (dirs @ unit(np.array([0.4, -0.3, 0.6])) - 1.0))
    base = 0.2 + 0.1 * dirs[..., 2:3] + 0.05 * rng.random((height, width, 3))
    return base + 50.0 * spot[..., None] * np.array([1.0, 0.8, 0.6])


def test_equirectangular_mappings_match_their_twin():
    d = _directions(4096, 3)
    x = {"d": f32(d), "s": f32(3.0 * d)}
    bodies = {
        "uv": "result = vec4(equirect_uv(d.xyz), node_direction_to_equirectangular(s.xyz));",
        "ball": "result = vec4(node_direction_to_mirror_ball(s.xyz), 0.0, 0.0);",
        "back": "result = vec4(equirect_direction(equirect_uv(d.xyz)), 0.0);",
    }
    out = run_on_gpu(lambda: {k: probe(NODE_LIB, b, x) for k, b in bodies.items()})
    d = x["d"].astype(np.float64)
    uv = twin.direction_to_equirectangular(d)
    # u wraps at the back (atan2 of -0 and +0): compare on the circle. llvmpipe's acos is
    # good to ~1.5e-4 rad (5e-5 in v), a tenth of a 2K map's texel.
    du = np.abs(((out["uv"][:, 0] - uv[:, 0]) + 0.5) % 1.0 - 0.5)
    assert du.max() < 2e-6 and np.abs(out["uv"][:, 1] - uv[:, 1]).max() < 1e-4
    assert np.abs(out["uv"][:, 2:] - out["uv"][:, :2]).max() < 1e-4
    # The mirror ball's map divides by |d - (0, 1, 0)|: away from the point straight behind.
    away = d[:, 1] < 0.995
    ball = twin.direction_to_mirror_ball(d)
    assert_matches("mirror ball", out["ball"][away, :2], ball[away])
    assert np.abs(out["back"][:, :3] - d).max() < 2e-4
    _ = node_twin  # the projections of the Image node: test_twin_nodes.py


def test_lat_long_lookups_match_their_twin():
    image = _map(32, 16, 1)
    levels = box_levels(np.concatenate([image, np.ones((16, 32, 1))], axis=2))
    atlas = pack_atlas(levels, np.float32)
    d = _directions(4096, 4)
    lod = np.random.default_rng(5).uniform(0.0, len(levels) - 1, 4096)
    uv = np.random.default_rng(6).uniform(-0.1, 1.1, (4096, 2))
    uv[:64, 1] = np.linspace(0.0, 1.0, 64)[::-1] * 0.02 + np.repeat([0.0, 0.98], 32)  # poles
    x = {"d": f32(d), "lod": f32(lod), "uv": f32(uv)}
    bodies = {
        "linear": "result = equirect_rect_linear(image, uv.xy, ivec2(0), textureSize(image, 0));",
        "lod": "result = vec4(equirect_lod_linear(atlas, d.xyz, lod.x), 0.0);",
    }
    textures = {"image": np.concatenate([image, np.ones((16, 32, 1))], axis=2), "atlas": atlas}
    out = run_on_gpu(lambda: {k: probe(LIB, b, x, textures=textures) for k, b in bodies.items()})
    d64, lod64 = x["d"].astype(np.float64), x["lod"].astype(np.float64).reshape(-1)
    bilinear = twin.equirect_bilinear_uv(image, x["uv"].astype(np.float64))
    assert_matches("equirect bilinear", out["linear"][:, :3], bilinear)
    levels3 = [level[..., :3] for level in levels]
    # Through equirect_uv (llvmpipe's acos: 5e-5 in v, on this map's gradients ~3e-4 of its peak).
    trilinear = twin.equirect_lod(levels3, d64, lod64)
    err = np.abs(out["lod"][:, :3] - trilinear).max() / trilinear.max()
    assert err < 1e-3, err


def test_lobe_radiance_matches_its_twin():
    image = _map(64, 32, 2)
    levels = box_levels(np.concatenate([image, np.ones((32, 64, 1))], axis=2))
    atlas = pack_atlas(levels, np.float32)
    n = 2048
    rng = np.random.default_rng(7)
    N = _directions(n, 8)
    V = unit(rng.normal(size=(n, 3)))
    V = np.where((np.sum(N * V, 1) < 0)[:, None], -V, V)
    V[:200] = unit(V[:200] - N[:200] * np.sum(N[:200] * V[:200], 1)[:, None] + 1e-3 * N[:200])
    V[200:300] = N[200:300]
    alpha = rng.choice([0.0, 1e-3, 0.04, 0.25, 0.6, 1.0], n)
    shift = rng.random((n, 2))
    x = {"N": f32(N), "V": f32(V), "p": f32(np.column_stack([alpha, shift]))}
    body = (
        "result = vec4(world_lobe_radiance_at(atlas, normalize(N.xyz), normalize(V.xyz), p.x, "
        "p.yz, 8, 32.0), 0.0);"
    )
    out = probe(LIB, body, x, textures={"atlas": atlas})
    N64, V64, p64 = (x[k].astype(np.float64) for k in ("N", "V", "p"))
    N64, V64 = unit(N64), unit(V64)
    ref = twin.lobe_radiance(
        [lv[..., :3] for lv in levels], N64, V64, p64[:, 0], p64[:, 1:], 8, 32.0
    )
    assert np.isfinite(out).all() and (out[:, :3] >= 0.0).all()
    # A sample that lands on a level boundary in one precision and not the other moves the
    # estimate by a level's difference: compare the many that agree tightly, and all loosely.
    err = np.abs(out[:, :3] - ref).max(axis=1) / max(ref.max(), 1e-9)
    assert np.mean(err < 1e-4) > 0.98, np.sort(err)[-20:]
    assert err.max() < 0.05
