"""The Principled BSDF's GLSL (shaders/lighting/principled.glsl) on the GPU against its float64
twin (addon/reference/principled.py): Fresnel (dielectric, F82 tint), the GGX lobe and the
energy compensation, on >= 10^4 points including grazing angles, roughness 0 and IOR 1.
The whole material against Cycles: test_principled_cycles.py."""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32, unit
from lucent.reference import principled as twin

LIB = ("guards.glsl", "lights.glsl", "ggx_sampling.glsl", "principled.glsl")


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


def test_anisotropic_functions_match_their_twin():
    """The anisotropic GGX lobe (Cycles' bsdf_aniso_D / bsdf_aniso_lambda) in the default
    tangent's frame (principled_tangent: radial about Z from the Generated coordinate, turned
    about N), with degenerate tangents (on the Z axis, along N) and anisotropy 0 and 1."""
    rng = np.random.default_rng(29)
    n = 16384
    smooth_N = unit(rng.normal(size=(n, 3)))
    N = unit(smooth_N + 0.3 * rng.normal(size=(n, 3)))  # a mapped normal
    radial = rng.normal(size=(n, 3))
    radial[:200] = 0.0  # on the object's Z axis
    radial[200:400] = smooth_N[200:400]  # along the normal
    V = unit(rng.normal(size=(n, 3)))
    V = np.where((np.sum(N * V, 1) < 0)[:, None], -V, V)
    L = unit(rng.normal(size=(n, 3)))
    L[400:900] = 2.0 * np.sum(N * V, 1)[400:900, None] * N[400:900] - V[400:900]  # the peak
    p = np.stack(
        [
            rng.choice([0.0, 0.02, 0.1, 0.3, 0.7, 1.0], n),  # alpha
            rng.choice([0.0, 0.5, 0.8, 1.0], n),  # anisotropic
            rng.random(n) * 2.0 - 0.5,  # rotation (turns)
            np.zeros(n),
        ],
        axis=1,
    )
    x = {k: f32(v) for k, v in dict(sN=smooth_N, N=N, R=radial, V=V, L=L, p=p).items()}
    bodies = {
        "frame": "vec3 X, Y; principled_tangent(sN.xyz, N.xyz, R.xyz, p.z, X, Y);"
        "result = vec4(X, 0.0);",
        "lobe": "vec3 X, Y; principled_tangent(sN.xyz, N.xyz, R.xyz, p.z, X, Y);"
        "float c; float v = ggx_single_scatter_aniso(N.xyz, X, Y, L.xyz, V.xyz, "
        "anisotropic_alphas(p.x, p.y), c); result = vec4(v, c, 0.0, 0.0);",
    }
    out = run_on_gpu(lambda: {k: probe(LIB, b, x) for k, b in bodies.items()})
    sN, N, R, V, L = (x[k].astype(np.float64) for k in ("sN", "N", "R", "V", "L"))
    p = x["p"].astype(np.float64)
    X, Y = twin.principled_tangent(sN, N, R, p[:, 2])
    regular = np.arange(n) >= 400  # a degenerate tangent's fallback frame may differ in sign
    assert_matches("tangent X", out["frame"][regular, :3], X[regular])
    ax, ay = twin.anisotropic_alphas(p[:, 0], p[:, 1])
    lobe, _c = twin.ggx_single_scatter_aniso(N, X, Y, L, V, ax, ay)
    assert_matches(
        "aniso ggx", out["lobe"][regular, 0], lobe[regular], groups=np.round(p[regular, 0], 3)
    )
    assert np.isfinite(out["lobe"]).all() and (out["lobe"][:, 0] >= 0).all()
    iso, _c = twin.ggx_single_scatter(N, L, V, p[:, 0])
    round_ = p[:, 1] == 0.0
    np.testing.assert_allclose(lobe[round_], iso[round_], rtol=1e-6, atol=1e-12)


def test_oren_nayar_matches_its_twin():
    """Cycles' Oren-Nayar (Diffuse Roughness): the lobe with its multiple scattering, at
    grazing views and lights, roughness 0 to 1 and black to white albedo."""
    rng = np.random.default_rng(31)
    n = 16384
    N = np.broadcast_to([0.0, 0.0, 1.0], (n, 3)).copy()
    L = unit(rng.normal(size=(n, 3)))
    V = unit(rng.normal(size=(n, 3)) + [0.0, 0.0, 0.3])
    V[:500, 2], L[500:1000, 2] = 1e-7, 1e-7
    V[:500], L[500:1000] = unit(V[:500]), unit(L[500:1000])
    albedo = rng.choice([0.0, 0.3, 1.0], size=(n, 3))
    sigma = rng.choice([1e-5, 0.2, 0.7, 1.0], n)
    x = {k: f32(v) for k, v in dict(N=N, L=L, V=V, albedo=albedo, sigma=sigma[:, None]).items()}
    body = (
        "vec3 ms = oren_nayar_multiscatter(albedo.rgb, sigma.x, dot(N.xyz, V.xyz));"
        "result = vec4(oren_nayar_cos(N.xyz, L.xyz, V.xyz, sigma.x, ms), 0.0);"
    )
    out = run_on_gpu(lambda: probe(LIB, body, x))
    s = x["sigma"].astype(np.float64)[:, 0]
    N, L, V = (x[k].astype(np.float64) for k in "NLV")
    ms = twin.oren_nayar_multiscatter(x["albedo"].astype(np.float64), s, np.sum(N * V, 1))
    assert_matches("oren-nayar", out[:, :3], twin.oren_nayar_cos(N, L, V, s, ms))


def test_per_pixel_dielectric_matches_its_twin():
    """principled_dielectric (a graph on IOR, Specular IOR Level or Specular Tint) against the
    twin's dielectric(), which prepares the per-material constants: IOR below 1, 1 and
    above, levels 0 / 0.5 / 1 / 2 (the F0 clamp), black to white tints."""
    rng = np.random.default_rng(37)
    n = 4000
    ior = rng.choice([0.5, 1.0, 1.0001, 1.33, 1.5, 2.5, 4.0], n)
    level = rng.choice([0.0, 0.2, 0.5, 1.0, 2.0], n)
    tint = rng.choice([0.0, 0.5, 1.0], size=(n, 3))
    x = {"p": f32(np.stack([ior, level], 1)), "tint": f32(tint)}
    body = (
        "float eta, f0_eta; vec3 f0t, fss;"
        "principled_dielectric(p.x, p.y, tint.rgb, eta, f0_eta, f0t, fss);"
        "result = vec4(eta, f0_eta, fss.r, f0t.g);"
    )
    out = run_on_gpu(lambda: probe(LIB, body, x))
    p = x["p"].astype(np.float64)
    expected = np.array(
        [
            (eta, f0_eta, fss[0], f0t[1])
            for (eta, f0_eta, f0t, fss) in (
                twin.dielectric(i, lv, t)
                for i, lv, t in zip(p[:, 0], p[:, 1], x["tint"], strict=True)
            )
        ]
    )
    assert_matches("eta", out[:, 0], expected[:, 0], groups=np.round(p[:, 0], 4))
    assert_matches("F0(eta), Fss, tinted F0", out[:, 1:], expected[:, 1:])


def test_ensure_valid_specular_reflection_matches_its_twin():
    """Cycles' Bump Map Correction on the GPU: shading normals tilted up to ~70 degrees from
    the triangle's, views down to grazing; the raised normal's reflection is above the surface."""
    rng = np.random.default_rng(47)
    n = 16384
    Ng = unit(rng.normal(size=(n, 3)))
    N = unit(Ng + rng.normal(size=(n, 3)) * rng.choice([0.05, 0.5, 2.0], (n, 1)))
    N = np.where((np.sum(N * Ng, 1) < 0)[:, None], -N, N)
    wi = unit(rng.normal(size=(n, 3)))
    wi = np.where((np.sum(wi * Ng, 1) < 0)[:, None], -wi, wi)
    wi[:300] = unit(wi[:300] - np.sum(wi[:300] * Ng[:300], 1)[:, None] * Ng[:300] * 0.999)
    x = {k: f32(v) for k, v in dict(Ng=Ng, N=N, I=wi).items()}
    out = run_on_gpu(
        lambda: probe(
            LIB, "result = vec4(ensure_valid_specular_reflection(Ng.xyz, I.xyz, N.xyz), 0.0);", x
        )
    )
    Ng, N, wi = (x[k].astype(np.float64) for k in ("Ng", "N", "I"))
    expected = twin.ensure_valid_specular_reflection(Ng, wi, N)
    # Views within ~3 degrees of the triangle (wi.Ng < 0.05) make the quartic's root
    # ill-conditioned in float32 (b^2 - 4ac cancels): there the GPU is held to 1e-3 instead.
    conditioned = np.sum(wi * Ng, 1) > 0.05
    assert_matches("ensure_valid_specular_reflection", out[conditioned, :3], expected[conditioned])
    assert np.abs(out[~conditioned, :3] - expected[~conditioned]).max() < 1e-3
    R = 2.0 * np.sum(expected * wi, 1)[:, None] * expected - wi
    threshold = np.minimum(0.9 * np.sum(wi * Ng, 1), 0.01)
    assert (np.sum(R * Ng, 1) >= threshold - 1e-6).all()
    changed = np.abs(expected - N).max(1) > 1e-12
    assert 500 < changed.sum() < n - 500  # the sweep has both kinds
