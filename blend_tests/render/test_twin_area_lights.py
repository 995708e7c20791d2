"""shaders/lighting/area_lights.glsl on the GPU against its float64 twin
(lucent.reference.area_lights): the horizon-clipped edge sum of rectangles and ellipses of
0.01-3 m, rotated, seen from 0.05-100 m by receivers of every orientation (so the horizon cuts
many of them), and the emitter's ray hit the glossy quadrature uses.

Tolerance and method: devkit/twin_checks.py. The twin against the emitter's dense integral and
closed forms: blend_tests/unit/test_reference_area_lights.py.
"""

import numpy as np

from devkit.gpu_probe import probe
from devkit.twin_checks import assert_matches, f32, rotations, unit
from lucent.core.variant import SURFACE_FRAGMENT_LIBRARY
from lucent.reference.area_lights import vector_irradiance

LIB = SURFACE_FRAGMENT_LIBRARY


def _sweep(n=12000):
    rng = np.random.default_rng(21)
    rot = rotations(rng, n)
    size = 10.0 ** rng.uniform(-2.0, 0.5, (n, 2))
    half_x = rot[:, :, 0] * (0.5 * size[:, :1])
    half_y = rot[:, :, 1] * (0.5 * size[:, 1:])
    center = rng.uniform(-3.0, 3.0, (n, 3))
    axis = -rot[:, :, 2]  # the side it lights
    distance = 10.0 ** rng.uniform(np.log10(0.05), 2.0, n)
    direction = unit(rng.normal(size=(n, 3)))
    direction *= np.sign(np.sum(direction * axis, axis=1))[:, None]  # mostly in front
    behind = rng.uniform(size=n) < 0.05
    direction[behind] *= -1.0
    P = center + direction * distance[:, None]
    N = unit(rng.normal(size=(n, 3)))
    facing = rng.uniform(size=n) < 0.4  # some face the light, the others cut it or miss it
    N[facing] = unit(center[facing] - P[facing] + rng.normal(size=(facing.sum(), 3)))
    ellipse = rng.uniform(size=n) < 0.5
    decade = np.floor(np.log10(distance / size.max(axis=1))).astype(int)
    groups = np.array(
        [f"{'ellipse' if e else 'rect'} d/size~1e{d}" for e, d in zip(ellipse, decade, strict=True)]
    )
    inputs = {
        "P": P,
        "N": N,
        "center": center,
        "half_x": half_x,
        "half_y": np.concatenate([half_y, ellipse[:, None].astype(float)], axis=1),
    }
    return {k: f32(v) for k, v in inputs.items()}, ellipse, groups


def test_area_vector_irradiance_gpu_matches_twin():
    inputs, ellipse, groups = _sweep()
    gpu = probe(
        LIB,
        "result.xyz = area_vector_irradiance(P.xyz, N.xyz, center.xyz, half_x.xyz, half_y.xyz,"
        " half_y.w > 0.5);",
        inputs,
    )[:, :3]
    twin = np.empty_like(gpu, dtype=np.float64)
    for shape in (False, True):
        m = ellipse == shape
        twin[m] = vector_irradiance(
            inputs["P"][m],
            inputs["N"][m],
            inputs["center"][m],
            inputs["half_x"][m],
            inputs["half_y"][m, :3],
            shape,
        )
    # The irradiance itself (Phi . N) and the vector the glossy quadrature normalises by.
    N, rel = inputs["N"], inputs["center"] - inputs["P"]
    e_gpu = np.sum(gpu * N, axis=1)
    e_twin = np.sum(twin * N, axis=1)
    # Where the horizon cuts the light, the cut moves with float32's rounding of the height
    # dot(center - P, N) (a few ulps of |center - P|) over the light's extent across it: a
    # small light far away is ill-conditioned there (1e-4 at 1000 sizes), so those points
    # are held to that bound instead.
    span = np.abs(np.sum(inputs["half_x"] * N, 1)) + np.abs(np.sum(inputs["half_y"][:, :3] * N, 1))
    height = np.sum(rel * N, axis=1)
    cut = np.abs(height) < span
    conditioning = 8 * 2.0**-24 * np.linalg.norm(rel, axis=1) / np.maximum(span, 1e-30)
    ill = cut & (conditioning > 1e-5)
    # The scale of those errors: the whole light's irradiance there (facing its centre).
    toward = unit(rel)
    full = np.zeros(len(N))
    for shape in (False, True):
        m = ellipse == shape
        args = (inputs["center"][m], inputs["half_x"][m], inputs["half_y"][m, :3], shape)
        full[m] = np.linalg.norm(vector_irradiance(inputs["P"][m], toward[m], *args), axis=1)
    assert cut.sum() > 2000 and (e_twin == 0).sum() > 500  # cut, and behind or below
    well = ~ill
    assert_matches("area_vector_irradiance . N", e_gpu[well], e_twin[well], groups[well])
    assert_matches("area_vector_irradiance", gpu[well], twin[well], groups[well])
    # (measured: up to 12 x conditioning x the whole light's irradiance; a wrong clip would be
    # off by the sliver itself, and the 11 900 well-conditioned points hold it at 1e-4)
    bound = 1e-4 * full[ill] + 32.0 * conditioning[ill] * full[ill]
    ratio = np.abs(e_gpu[ill] - e_twin[ill]) / np.maximum(bound, 1e-37)
    print(f"ill-conditioned: {ill.sum()} points, worst err / bound {ratio.max():.3g}")
    assert (np.abs(e_gpu[ill] - e_twin[ill]) <= bound).all()
    assert (e_gpu >= -1e-6 * full).all()


def test_area_light_hit_gpu_matches_geometry():
    """Rays towards points of the emitter hit it (at their distance), rays past its edge or
    from behind do not: against the exact answer, away from the edge by 1e-3 of its size."""
    rng = np.random.default_rng(22)
    n = 8000
    rot = rotations(rng, n)
    half_x, half_y = rot[:, :, 0] * 0.6, rot[:, :, 1] * 0.3
    axis = -rot[:, :, 2]
    center = rng.uniform(-2, 2, (n, 3))
    ellipse = rng.uniform(size=n) < 0.5
    local = rng.uniform(-1.3, 1.3, (n, 2))
    inside = np.where(ellipse, np.sum(local**2, axis=1) <= 1.0, np.abs(local).max(axis=1) <= 1.0)
    edge = np.where(
        ellipse,
        np.abs(np.sqrt(np.sum(local**2, axis=1)) - 1.0),
        np.abs(np.abs(local).max(axis=1) - 1.0),
    )
    target = center + local[:, :1] * half_x + local[:, 1:] * half_y
    front = rng.uniform(size=n) < 0.85
    P = center + np.where(front[:, None], 1.0, -1.0) * axis * rng.uniform(0.2, 5.0, (n, 1))
    P += rng.normal(scale=0.5, size=(n, 3))
    L = unit(target - P)
    inputs = {
        "P": P,
        "L": L,
        "center": center,
        "half_x": half_x,
        "half_y": np.concatenate([half_y, ellipse[:, None].astype(float)], axis=1),
        "axis": axis,
    }
    inputs = {k: f32(v) for k, v in inputs.items()}
    out = probe(
        LIB,
        "float t; bool hit = area_light_hit(P.xyz, L.xyz, center.xyz, half_x.xyz, half_y.xyz,"
        " axis.xyz, half_y.w > 0.5, t); result = vec4(hit ? 1.0 : 0.0, t, 0.0, 0.0);",
        inputs,
    )
    lit_side = np.sum((P - center) * axis, axis=1) > 0
    expected = inside & lit_side
    clear = edge > 1e-3
    assert (out[clear, 0] == expected[clear]).all()
    distance = np.linalg.norm(target - P, axis=1)
    hits = expected & clear
    np.testing.assert_allclose(out[hits, 1], distance[hits], rtol=1e-4)
    assert hits.sum() > 2000 and (~expected & clear).sum() > 2000
