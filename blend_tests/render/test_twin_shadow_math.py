"""The shadow lookup's maths (shaders/shadows/shadow_math.glsl) on the GPU against its float64
twin (addon/reference/shadow_math.py), on >= 10^4 points including N.L = 0 exactly, N = +-L,
back-facing light and zero texels. The twin's limits:
blend_tests/unit/test_reference_shadow_math.py."""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import f32, unit
from lucent.reference import shadow_math as twin

LIB = ("guards.glsl", "shadow_math.glsl")
# float32 on the GPU: 1e-4 of each sweep's peak, the project's twin tolerance. Near grazing
# light tan(theta) amplifies float32 rounding of N.L by 1/(N.L)^2 (measured: 2e-5 of the peak);
# formula errors show up at 1e-3 or more.
TOLERANCE = 1e-4


def _inputs(n=12000, seed=7):
    rng = np.random.default_rng(seed)
    N = unit(rng.normal(size=(n, 3)))
    L = unit(rng.normal(size=(n, 3)))
    L[:500] = N[:500]  # facing the light: no offset, bias = constant
    L[500:1000] = -N[500:1000]  # light from behind
    perp = unit(np.cross(N[1000:1500], rng.normal(size=(500, 3))))
    L[1000:1500] = perp  # N.L = 0 (to rounding): tan capped
    P = rng.normal(size=(n, 3)) * 5.0
    texel = np.abs(rng.normal(size=n)) * 0.01
    texel[1500:1600] = 0.0
    params = np.stack(
        [
            np.abs(rng.normal(size=n)) * 2,
            np.abs(rng.normal(size=n)) * 2,
            np.abs(rng.normal(size=n)) * 3,
            rng.integers(0, 2, n),
        ],
        axis=1,
    )
    d = rng.normal(size=(n, 3))
    d[:100] = [[1.0, 1.0, 1.0]] * 100  # exact ties between axes
    return {k: f32(v) for k, v in dict(N=N, L=L, P=P, texel=texel, params=params, d=d).items()}


def test_shadow_math_matches_its_twin():
    x = _inputs()
    bodies = {
        "offset": "result = vec4(shadow_offset_point(P.xyz, N.xyz, L.xyz, texel.x, params.z), 0.0);",
        "bias": "result = vec4(shadow_depth_bias(N.xyz, L.xyz, texel.x, params.x, params.y));",
        "face": "result = vec4(float(cube_face(d.xyz)));",
        "pcss": "result = vec4(pcss_penumbra(P.x * P.x + 1.0, P.y * P.y, params.z, "
        "params.w > 0.5));",
    }
    out = run_on_gpu(lambda: {k: probe(LIB, b, x) for k, b in bodies.items()})
    expected = {
        "offset": twin.shadow_offset_point(x["P"], x["N"], x["L"], x["texel"], x["params"][:, 2]),
        "bias": twin.shadow_depth_bias(
            x["N"], x["L"], x["texel"], x["params"][:, 0], x["params"][:, 1]
        ),
        "face": twin.cube_face(x["d"]),
        "pcss": twin.pcss_penumbra(
            x["P"][:, 0] ** 2 + 1.0, x["P"][:, 1] ** 2, x["params"][:, 2], x["params"][:, 3] > 0.5
        ),
    }
    # At N.L = 0 the side the offset takes is a coin flip of rounding (both are right: the
    # light grazes the surface); there only the offset's length is compared.
    NoL = np.abs(np.sum(x["N"] * x["L"], axis=1))
    sided = NoL > 1e-5
    atol = TOLERANCE * np.abs(expected["offset"]).max()
    np.testing.assert_allclose(out["offset"][sided, :3], expected["offset"][sided], atol=atol)
    np.testing.assert_allclose(
        np.linalg.norm(out["offset"][~sided, :3] - x["P"][~sided], axis=1),
        np.linalg.norm(expected["offset"][~sided] - x["P"][~sided], axis=1),
        atol=atol,
    )
    np.testing.assert_allclose(
        out["bias"][:, 0], expected["bias"], atol=TOLERANCE * expected["bias"].max()
    )
    np.testing.assert_array_equal(out["face"][:, 0], expected["face"])
    big = np.abs(expected["pcss"]) < 1e6  # blocker ~0 makes the perspective form huge
    np.testing.assert_allclose(
        out["pcss"][big, 0],
        expected["pcss"][big],
        rtol=1e-5,
        atol=TOLERANCE * expected["pcss"][big].max(),
    )
    for name, values in out.items():
        assert np.isfinite(values).all(), name


def test_the_shadow_pass_value_matches_its_twin():
    """With shadows over without per channel, averaged: channels no light reaches (0, and
    below the guard) read 0; partly and fully shadowed, coloured light."""
    rng = np.random.default_rng(11)
    n = 4000
    unshadowed = np.abs(rng.normal(size=(n, 3))) * 10.0 ** rng.uniform(-3, 3, (n, 1))
    unshadowed[:300, 0] = 0.0  # a blue or green light alone
    unshadowed[300:400] = 1e-14  # below the guard: none reaches
    lit = unshadowed * rng.uniform(0.0, 1.0, (n, 3))
    lit[400:600] = 0.0  # in full shadow
    lit[600:800] = unshadowed[600:800]  # in full light
    x = {"lit": f32(lit), "unshadowed": f32(unshadowed)}
    body = "result = vec4(shadow_pass_value(lit.xyz, unshadowed.xyz));"
    out = run_on_gpu(lambda: probe(LIB, body, x))[:, 0]
    expected = twin.shadow_pass_value(x["lit"], x["unshadowed"])
    np.testing.assert_allclose(out, expected, atol=TOLERANCE)
    assert np.all(expected[300:400] == 0.0) and np.all(expected[400:600] == 0.0)
    np.testing.assert_allclose(expected[600:800], 1.0)
    assert np.isfinite(out).all()
