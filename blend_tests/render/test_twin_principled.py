"""The Principled BSDF's GLSL (shaders/lighting/principled.glsl) on the GPU against its float64
twin (addon/reference/principled.py): Fresnel (dielectric, F82 tint), the GGX lobe and the
energy compensation, on >= 10^4 points including grazing angles, roughness 0 and IOR 1.
The whole material against Cycles: test_principled_cycles.py."""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32, unit
from lucent.reference import principled as twin

LIB = ("guards.glsl", "principled.glsl")


def _inputs(n=16384, seed=11):
    rng = np.random.default_rng(seed)
    N = np.broadcast_to([0.0, 0.0, 1.0], (n, 3)).copy()
    L = unit(rng.normal(size=(n, 3)))
    V = unit(rng.normal(size=(n, 3)) + [0.0, 0.0, 0.3])
    V[:500, 2] = 1e-3  # grazing view
    V[:500] = unit(V[:500])
    L[500:1000] = V[500:1000] * [-1.0, -1.0, 1.0]  # mirror direction: the lobe's peak
    params = np.stack(
        [
            rng.choice([0.0, 0.02, 0.1, 0.3, 0.7, 1.0], n),  # alpha
            rng.choice([1.0, 1.0001, 1.33, 1.5, 2.5], n),  # eta
            rng.random(n),  # cos
            rng.random(n),  # e
        ],
        axis=1,
    )
    f0 = rng.random((n, 3))
    tint = rng.choice([0.0, 0.5, 1.0], size=(n, 3))
    return {k: f32(v) for k, v in dict(N=N, L=L, V=V, params=params, f0=f0, tint=tint).items()}


def test_principled_functions_match_their_twin():
    x = _inputs()
    bodies = {
        "fresnel_dielectric": "result = vec4(fresnel_dielectric(params.z, params.y));",
        "fresnel_f82": "vec3 b = (f0.rgb + (1.0 - f0.rgb) * pow(6.0 / 7.0, 5.0)) * "
        "(7.0 / pow(6.0 / 7.0, 6.0)) * (1.0 - tint.rgb);"
        "result = vec4(fresnel_f82(params.z, f0.rgb, b), 0.0);",
        "ggx": "float c; float v = ggx_single_scatter(N.xyz, L.xyz, V.xyz, params.x, c);"
        "result = vec4(v, c, 0.0, 0.0);",
        "multiscatter": "result = vec4(multiscatter_lobe(f0.rgb, max(params.w, 0.05), "
        "params.z), 0.0);",
    }
    out = run_on_gpu(lambda: {k: probe(LIB, b, x) for k, b in bodies.items()})
    p = x["params"].astype(np.float64)
    f0, tint = x["f0"].astype(np.float64), x["tint"].astype(np.float64)
    ggx, cos_hv = twin.ggx_single_scatter(x["N"], x["L"], x["V"], p[:, 0])
    expected = {
        "fresnel_dielectric": twin.fresnel_dielectric(p[:, 2], p[:, 1]),
        "fresnel_f82": twin.fresnel_f82(p[:, 2], f0, twin.f82_tint_b(f0, tint)),
        "multiscatter": twin.multiscatter(f0, np.maximum(p[:, 3], 0.05)[:, None], p[:, 2, None])[0],
    }
    for name, value in expected.items():
        gpu = out[name][:, :3] if value.ndim == 2 else out[name][:, 0]
        assert_matches(name, gpu, value)
    # The lobe, grouped by roughness (its peak grows as alpha -> 0).
    assert_matches("ggx", out["ggx"][:, 0], ggx, groups=np.round(p[:, 0], 3))
    lit = ggx > 0
    assert_matches("ggx H.V", out["ggx"][lit, 1], cos_hv[lit])
    assert (out["ggx"][p[:, 0] == 0.0, 0] == 0.0).all()  # a mirror gets no highlight


def test_table_lookups_match_their_twin():
    """Cycles' tables read at per-pixel roughness (principled.glsl ggx_e_at, s_ior_at) against
    principled_tables.ggx_e_at / s_ior_at, on the textures the renderer uploads."""
    from lucent.reference import principled_tables as pt

    rng = np.random.default_rng(41)
    n = 12000
    rough, mu = rng.random(n), rng.random(n)
    rough[:200], mu[200:400] = 0.0, 1.0  # the table edges
    t = pt.tables()
    e_table = np.zeros((32, 32, 4))
    e_table[..., 0] = t["ggx_E"]
    s_table = np.zeros((16, 256, 4))
    s_table[..., 0] = np.concatenate(list(t["ggx_gen_schlick_ior_s"]), axis=1)
    x = {"p": f32(np.stack([rough, mu], 1))}
    z = float(twin.f0_from_ior(1.5) ** 0.25)
    out = run_on_gpu(
        lambda: probe(
            LIB,
            f"result = vec4(ggx_e_at(e_table, p.x, p.y), s_ior_at(s_table, p.x, p.y, {z!r}), 0.0, 0.0);",
            x,
            textures={"e_table": f32(e_table), "s_table": f32(s_table)},
        )
    )
    p = x["p"].astype(np.float64)
    assert_matches("ggx_e_at", out[:, 0], pt.ggx_e_at(p[:, 0], p[:, 1]))
    assert_matches("s_ior_at", out[:, 1], pt.s_ior_at(p[:, 0], p[:, 1], z))
