"""The sheen layer's GLSL (shaders/lighting/sheen.glsl) on the GPU against its float64 twin
(addon/reference/sheen.py): the LTC fit and albedo over view cosine and roughness (including
roughness 0 and grazing views) and the lobe towards random lights. The whole material
against Cycles: test_principled_cycles.py (the detail set)."""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32, unit
from lucent.reference import sheen as twin

LIB = ("guards.glsl", "lights.glsl", "sheen.glsl")


def _inputs(n=16384, seed=23):
    rng = np.random.default_rng(seed)
    N = unit(rng.normal(size=(n, 3)))
    V = unit(rng.normal(size=(n, 3)))
    V = np.where((np.sum(N * V, 1) < 0)[:, None], -V, V)
    V[:300] = N[:300]  # V along N: the frame's fallback
    L = unit(rng.normal(size=(n, 3)))
    p = np.stack([rng.random(n), rng.choice([0.0, 0.001, 0.05, 0.3, 0.7, 1.0], n)], 1)
    p[:400, 0] = rng.choice([0.0, 1e-4, 1.0], 400)  # grazing and normal views
    return {k: f32(v) for k, v in dict(N=N, V=V, L=L, p=p).items()}


def test_sheen_functions_match_their_twin():
    x = _inputs()
    bodies = {
        "ltc": "result = vec4(sheen_ltc(p.x, p.y), 0.0);",
        "lobe": "vec3 T, B; sheen_frame(N.xyz, V.xyz, T, B);"
        "vec3 ltc = sheen_ltc(dot(N.xyz, V.xyz), p.y);"
        "result = vec4(sheen_lobe(N.xyz, T, B, L.xyz, ltc.x, ltc.y), ltc.z, 0.0, 0.0);",
    }
    out = run_on_gpu(lambda: {k: probe(LIB, b, x) for k, b in bodies.items()})
    p = x["p"].astype(np.float64)
    N, V, L = (x[k].astype(np.float64) for k in "NVL")
    a, b, albedo = twin.sheen_ltc(p[:, 0], p[:, 1])
    assert_matches("sheen a", out["ltc"][:, 0], a)
    assert_matches("sheen b", out["ltc"][:, 1], b)
    assert_matches("sheen albedo", out["ltc"][:, 2], albedo)
    a, b, albedo = twin.sheen_ltc(np.sum(N * V, 1), p[:, 1])
    lobe = twin.sheen_lobe(N, *twin.sheen_frame(N, V), L, a, b)
    assert_matches("sheen lobe", out["lobe"][:, 0], lobe, groups=np.round(p[:, 1], 3))
    assert np.isfinite(out["lobe"]).all() and (out["lobe"][:, 0] >= 0).all()
