"""shaders/surface/normal_map.glsl on the GPU against its float64 twin
(addon/reference/normal_map.py): the tangent-space normal map and Cycles' bump shadowing term
on 10^4 random frames, colours, signs, strengths and light directions."""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32, unit
from lucent.reference.normal_map import bump_normal, bump_shadowing_term, normal_map_tangent

LIB = ("guards.glsl", "normal_map.glsl")


def test_normal_map_matches_its_twin():
    rng = np.random.default_rng(21)
    n = 10000
    N = rng.normal(size=(n, 3)) * rng.uniform(0.5, 1.5, (n, 1))  # interpolated: not unit
    T = rng.normal(size=(n, 3))
    sign = rng.choice([-1.0, 1.0], n)
    colour = rng.random((n, 3))
    colour[:500] = [0.5, 0.5, 1.0]
    strength = rng.choice([0.0, 0.5, 1.0, 2.0], n)
    L = unit(rng.normal(size=(n, 3)))
    mapped = unit(N + rng.normal(size=(n, 3)) * 0.3)
    x = {
        k: f32(v)
        for k, v in dict(N=N, T=T, s=np.stack([sign, strength], 1), c=colour, L=L, M=mapped).items()
    }
    out = run_on_gpu(
        lambda: {
            "map": probe(
                LIB, "result = vec4(normal_map_tangent(N.xyz, T.xyz, s.x, c.rgb, s.y), 0.0);", x
            ),
            "bump": probe(
                LIB,
                "vec3 Ns = normalize(N.xyz);"
                "result = vec4(bump_shadowing_term(Ns, M.xyz, L.xyz, true), "
                "bump_shadowing_term(Ns, M.xyz, L.xyz, false), 0.0, 0.0);",
                x,
            ),
        }
    )
    twin = normal_map_tangent(x["N"], x["T"], x["s"][:, 0], x["c"], x["s"][:, 1])
    assert_matches("normal_map_tangent", out["map"][:, :3], twin)
    Ns = x["N"] / np.linalg.norm(x["N"].astype(np.float64), axis=1, keepdims=True)
    for k, diffuse in ((0, True), (1, False)):
        expected = bump_shadowing_term(Ns, x["M"], x["L"], diffuse)
        assert_matches(f"bump_shadowing_term diffuse={diffuse}", out["bump"][:, k], expected)


def test_bump_normal_matches_its_twin():
    """bump_normal on random unit normals, pixel differentials (mirrored ones included: the
    determinant's sign), height differences, three strengths and an inverted distance."""
    rng = np.random.default_rng(22)
    n = 10000
    N = unit(rng.normal(size=(n, 3)))
    dPdx, dPdy = rng.normal(size=(n, 3)) * 0.01, rng.normal(size=(n, 3)) * 0.01
    dh = rng.normal(size=(n, 2)) * 0.002
    x = {k: f32(v) for k, v in dict(N=N, dx=dPdx, dy=dPdy, dh=dh).items()}
    cases = {(0.8, 0.1), (1.0, -0.05), (0.0, 0.1)}
    out = run_on_gpu(
        lambda: {
            case: probe(
                LIB,
                f"result = vec4(bump_normal(N.xyz, dx.xyz, dy.xyz, dh.x, dh.y, {case[0]}, "
                f"{case[1]}), 0.0);",
                x,
            )
            for case in cases
        }
    )
    for strength, distance in cases:
        twin = bump_normal(
            x["N"], x["dx"], x["dy"], x["dh"][:, 0], x["dh"][:, 1], strength, distance
        )
        assert_matches(f"bump_normal {strength} {distance}", out[(strength, distance)][:, :3], twin)


def test_object_space_normal_map_matches_its_twin():
    """Object / world / Blender-object space: a non-uniform normal matrix, both flips, back
    faces, strengths 0 / 0.5 / 1 / 2, and a neutral colour with strength 0 (N itself)."""
    from lucent.reference.normal_map import normal_map_object

    rng = np.random.default_rng(27)
    n = 10000
    N = unit(rng.normal(size=(n, 3)))
    colour = rng.random((n, 3))
    colour[:300] = 0.5  # the zero vector: falls back to N
    strength = rng.choice([0.0, 0.5, 1.0, 2.0], n)
    flip = rng.choice([1.0, -1.0], n)
    back = rng.random(n) < 0.3
    to_world = np.array([[0.0, -2.0, 0.0], [1.5, 0.0, 0.3], [0.0, 0.2, 0.7]])
    x = {k: f32(v) for k, v in dict(N=N, c=colour, s=np.stack([strength, flip, back], 1)).items()}
    matrix = ", ".join(repr(float(v)) for v in to_world.T.ravel())  # GLSL: by columns
    body = (
        f"mat3 m = mat3({matrix});"
        "result = vec4(normal_map_object(N.xyz, m, vec3(1.0, s.y, s.y), c.rgb, s.x, "
        "s.z > 0.5), 0.0);"
    )
    out = run_on_gpu(lambda: probe(LIB, body, x))
    flips = np.stack([np.ones(n), flip, flip], 1)
    twin = normal_map_object(x["N"], to_world, flips, x["c"], x["s"][:, 0], x["s"][:, 2] > 0.5)
    assert_matches("normal_map_object", out[:, :3], twin)
