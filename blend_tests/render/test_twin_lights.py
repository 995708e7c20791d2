"""shaders/lighting/lights.glsl on the GPU against its float64 twin (lucent.reference.lights):
spot_attenuation (wide cones at 1e-4 of the peak, narrow cones within float32 conditioning)
and light_sample for every kind.

Tolerance and method: see devkit/twin_checks.py. The twin against closed forms (Cycles'
smoothstep, inverse square, Lambertian area lights, elliptic cones):
blend_tests/unit/test_reference_lights.py.
"""

import math

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import (
    MEASURED,
    SPOT_BLENDS,
    SPOT_SIZES_DEG,
    TOL,
    assert_matches,
    cone_direction,
    f32,
    rotations,
    unit,
)
from lucent.core.blocks import KIND_CODES
from lucent.core.light_units import spot_cone
from lucent.core.variant import SURFACE_FRAGMENT_LIBRARY
from lucent.reference import guards
from lucent.reference.lights import LIGHT_AREA, LIGHT_SPOT, light_sample, spot_attenuation

LIB = SURFACE_FRAGMENT_LIBRARY
KIND_NAMES = {code: kind for kind, code in KIND_CODES.items()}

# -- spot_attenuation -----------------------------------------------------------------------


def _spot_sweep(rng, sizes_deg, blends, per_config):
    local, cos_half, smooth, config = [], [], [], []
    for size in sizes_deg:
        for blend in blends:
            c, s = spot_cone(math.radians(size), blend)
            half = 0.5 * math.radians(size)
            inner = math.acos(min(c + s, 1.0))
            n = per_config
            theta = np.concatenate(
                [
                    rng.uniform(0.0, math.pi, n * 4 // 10),
                    half + rng.choice([-1.0, 1.0], n * 4 // 10) * 10.0 ** rng.uniform(-6, -1.5),
                    inner + rng.choice([-1.0, 1.0], n // 10) * 10.0 ** rng.uniform(-6, -1.5),
                    [0.0, half, inner, math.pi],
                ]
            )
            theta = np.clip(theta, 0.0, math.pi)
            m = n - len(theta)
            length = 10.0 ** rng.uniform(-3, 3, len(theta))
            vec = cone_direction(theta, rng.uniform(0, 2 * math.pi, len(theta))) * length[:, None]
            tiny = unit(rng.normal(size=(m, 3))) * 1e-12  # |local|^2 below the guard
            tiny[: m // 2] = 0.0  # exactly at the light
            local.append(np.concatenate([vec, tiny]))
            cos_half.append(np.full(n, c))
            smooth.append(np.full(n, s))
            config.extend([f"size {size:g} blend {blend:g}"] * n)
    return (
        f32(np.concatenate(local)),
        f32(np.concatenate(cos_half)),
        f32(np.concatenate(smooth)),
        np.array(config),
    )


def _gpu_spot(local, cos_half, smooth):
    params = np.stack([cos_half, smooth], axis=1)
    return probe(
        LIB,
        "result.x = spot_attenuation(local.xyz, params.x, params.y);",
        {"local": local, "params": params},
    )[:, 0]


def _hard_edge(local, cos_half, smooth, width=1e-6):
    """Points of a blend-0 cone so close to its edge that float32 may fall on either side."""
    cos_angle = -local[:, 2] / np.sqrt(np.maximum(np.sum(local**2, axis=1), guards.MIN_LEN_SQ))
    return (smooth == 0.0) & (np.abs(cos_angle - cos_half) < width)


def test_spot_attenuation_gpu_matches_twin():
    rng = np.random.default_rng(2)
    local, cos_half, smooth, config = _spot_sweep(rng, SPOT_SIZES_DEG, SPOT_BLENDS, 420)
    assert len(local) >= 10**4
    gpu_out = _gpu_spot(local, cos_half, smooth)
    twin = spot_attenuation(local, cos_half, smooth)
    edge = _hard_edge(local, cos_half, smooth)
    # At a hard edge the GPU may round to the other side: 1 for 0 and 0 for 1.
    assert_matches("spot_attenuation", gpu_out, twin, config, either=(edge, 1.0 - twin))
    assert np.all((gpu_out >= 0.0) & (gpu_out <= 1.0))
    assert ((twin > 0) & (twin < 1)).sum() > 2000  # the blend region is well covered


def test_spot_attenuation_gpu_narrow_cones_within_float32_conditioning():
    """Narrow cones with a small blend are ill-conditioned in float32: the blend spans only
    `smooth` = (1 - cos_half) * blend in cosine, so an error e in cos(angle) (a few float32
    ulps, ~2.4e-7) moves the smoothstep by up to 1.5 e / smooth. The GPU must stay within that
    bound (plus the usual 1e-4); e.g. a 5 degree spot with blend 0.05 has a bound of 8e-3."""
    rng = np.random.default_rng(3)
    local, cos_half, smooth, config = _spot_sweep(rng, (2.0, 5.0, 10.0), (0.02, 0.05, 0.15), 600)
    local = local[np.sum(local**2, axis=1) > 0]  # the narrow sweep is about the blend band
    n = len(local)
    cos_half, smooth, config = cos_half[:n], smooth[:n], config[:n]
    gpu_out = _gpu_spot(local, cos_half, smooth)
    twin = spot_attenuation(local, cos_half, smooth)
    bound = TOL + 1.5 * 4 * 2.0**-24 / smooth
    err = np.abs(gpu_out - twin)
    MEASURED["spot_attenuation (narrow, err / bound)"] = float((err / bound).max())
    print(f"\nnarrow spots: max err {err.max():.3g}, max err/bound {(err / bound).max():.3g}")
    assert np.all(err <= bound)


# -- light_sample ---------------------------------------------------------------------------

LIGHT_BODY = """
  mat3 spot_frame = transpose(mat3(frame_x.xyz, frame_y.xyz, frame_z.xyz));
  LightSample s = light_sample(int(pos_kind.w), pos_kind.xyz, axis_soft.xyz, axis_soft.w,
                               intensity.rgb, shape, spot_frame, P.xyz);
"""


def _light_sweep():
    """Every kind, rotated and (spots) non-uniformly scaled frames, soft radius 0 and > 0,
    spot cones with blend 0..1 sampled densely at their edges, area lights at grazing angles,
    distances from 0 (at the light) to 10 m."""
    rng = np.random.default_rng(5)
    n_far, n_near = 9000, 3600
    n = n_far + n_near
    kind = rng.integers(0, 4, n)
    rot = rotations(rng, n)
    scale = np.where(rng.uniform(size=(n, 1)) < 0.7, rng.uniform(0.3, 3.0, (n, 3)), 1.0)
    frame = np.swapaxes(rot, 1, 2) / scale[:, :, None]  # rows: R^T / scale, as extract_light
    axis = -rot[:, :, 2]
    radius = rng.choice([0.0, 0.05, 0.5], n)
    intensity = rng.uniform(0.1, 100.0, (n, 3))
    size = np.radians(rng.choice(SPOT_SIZES_DEG, n))
    blend = rng.choice(SPOT_BLENDS, n)
    cos_half, smooth = np.cos(0.5 * size), (1.0 - np.cos(0.5 * size)) * blend
    # Direction in the light's scaled local frame: uniform, or at the cone edge, the blend's
    # inner edge, or (area lights) grazing the emitter's plane.
    half = 0.5 * size
    inner = np.arccos(np.minimum(cos_half + smooth, 1.0))
    jitter = rng.choice([-1.0, 1.0], n) * 10.0 ** rng.uniform(-6, -1.5, n)
    pick = rng.integers(0, 5, n)
    theta = np.select(
        [pick == 0, pick == 1, pick == 2, pick == 3],
        [
            np.arccos(rng.uniform(-1, 1, n)),
            half + jitter,
            inner + jitter,
            inner + (half - inner) * rng.uniform(size=n),  # inside the blend band
        ],
        np.where(kind == LIGHT_AREA, 0.5 * np.pi + jitter, half + jitter),
    )
    local_dir = cone_direction(np.clip(theta, 0, np.pi), rng.uniform(0, 2 * np.pi, n))
    world_dir = unit(np.einsum("nij,nj->ni", rot, scale * local_dir))
    dist = np.empty(n)
    dist[:n_far] = 10.0 ** rng.uniform(-1.0, 1.0, n_far)
    near_d = np.array([0.0, 1e-12, 1e-7, 1e-5, 1e-4, 1e-3])
    dist[n_far:] = rng.choice(near_d, n_near)
    light_pos = rng.uniform(-3.0, 3.0, (n, 3))
    light_pos[n_far:] = 0.0  # so that tiny offsets are representable in float32
    light_pos[n_far : n_far + 300] = rng.uniform(-3.0, 3.0, (300, 3))  # exactly at such a light
    dist[n_far : n_far + 300] = 0.0
    P = light_pos + world_dir * dist[:, None]  # P - light is along local_dir in the spot frame
    # Kind, radius and distance decade (or the exact near distance) make the groups.
    decade = np.where(
        np.arange(n) < n_far, np.floor(np.log10(np.maximum(dist, 1e-300))).astype(int), -99
    )
    where = np.where(np.arange(n) < n_far, [f"d~1e{d}" for d in decade], [f"d={d:g}" for d in dist])
    groups = np.array(
        [f"{KIND_NAMES[k]} r={r:g} {w}" for k, r, w in zip(kind, radius, where, strict=True)]
    )
    inputs = {
        "pos_kind": np.concatenate([light_pos, kind[:, None]], axis=1),
        "axis_soft": np.concatenate([axis, (radius**2)[:, None]], axis=1),
        "intensity": intensity,
        "shape": np.stack([cos_half, smooth], axis=1),
        "frame_x": frame[:, 0],
        "frame_y": frame[:, 1],
        "frame_z": frame[:, 2],
        "P": P,
    }
    return {k: f32(v) for k, v in inputs.items()}, groups


def _twin_light(inputs):
    frame = np.stack([inputs["frame_x"], inputs["frame_y"], inputs["frame_z"]], axis=1)
    return light_sample(
        inputs["pos_kind"][:, 3].astype(int),
        inputs["pos_kind"][:, :3],
        inputs["axis_soft"][:, :3],
        inputs["axis_soft"][:, 3],
        inputs["intensity"],
        inputs["shape"],
        frame,
        inputs["P"],
    )


def test_light_sample_gpu_matches_twin():
    inputs, groups = _light_sweep()
    assert len(groups) >= 10**4
    L_gpu, E_gpu = run_on_gpu(
        lambda: (
            probe(LIB, LIGHT_BODY + "  result = vec4(s.L, 0.0);", inputs)[:, :3],
            probe(LIB, LIGHT_BODY + "  result = vec4(s.irradiance, 0.0);", inputs)[:, :3],
        )
    )
    twin = _twin_light(inputs)

    # Spots with blend 0 right at their (elliptic) edge may round to either side in float32.
    kind = inputs["pos_kind"][:, 3].astype(int)
    frame = np.stack([inputs["frame_x"], inputs["frame_y"], inputs["frame_z"]], axis=1)
    d = inputs["pos_kind"][:, :3] - inputs["P"]
    local = np.einsum("nij,nj->ni", frame, -d)
    edge = (kind == LIGHT_SPOT) & _hard_edge(local, inputs["shape"][:, 0], inputs["shape"][:, 1])
    dist_sq = np.maximum(np.sum(d * d, axis=1) + inputs["axis_soft"][:, 3], guards.MIN_DIST_SQ)
    full = inputs["intensity"] / dist_sq[:, None]
    other_side = np.where(twin.irradiance > 0, 0.0, full)
    assert 0 < edge.sum() < 300

    assert_matches("light_sample L", L_gpu, twin.L, groups)
    assert_matches("light_sample irradiance", E_gpu, twin.irradiance, groups, (edge, other_side))
    # Physical: irradiance >= 0; L is a unit vector, or 0 exactly at a point light's centre.
    assert np.all(E_gpu >= 0.0) and np.all(twin.irradiance >= 0.0)
    norm = np.linalg.norm(L_gpu, axis=1)
    at_light = np.sum(d * d, axis=1) <= guards.MIN_LEN_SQ
    np.testing.assert_array_equal(L_gpu[at_light & (kind != 1)], 0.0)
    np.testing.assert_allclose(norm[~at_light], 1.0, atol=1e-6)
    # The sweep reaches what it claims to.
    assert at_light.sum() > 500 and (twin.irradiance.max(axis=1) > 1e9).any()
    spot = kind == LIGHT_SPOT
    spot_att = twin.irradiance[spot, 0] * dist_sq[spot] / inputs["intensity"][spot, 0]
    assert ((spot_att > 1e-3) & (spot_att < 0.999)).sum() > 200


def test_light_disc_directions_match_their_twin():
    """The glossy quadrature's directions and weights over a light's disc (point, spot, sun;
    soft and hard; odd and even counts; the shaded point at the light's centre)."""
    from lucent.reference.lights import light_disc_direction

    rng = np.random.default_rng(43)
    n = 12000
    kind = rng.choice([0, 1, 2], n)
    center = rng.normal(size=(n, 3)) * 4.0
    axis = unit(rng.normal(size=(n, 3)))
    P = rng.normal(size=(n, 3))
    P[:200] = center[:200]  # at the light
    radius = rng.choice([0.01, 0.25, 1.0, 3.0], n)
    soft = rng.random(n) < 0.7
    count = rng.choice([1, 2, 3, 4, 8], n)
    k = np.floor(rng.random(n) * count).astype(int)
    jitter = rng.random(n)
    x = {
        k_: f32(v)
        for k_, v in dict(
            c=np.column_stack([center, kind]),
            a=np.column_stack([axis, radius]),
            P=P,
            q=np.stack([soft, k, count, jitter], 1),
        ).items()
    }
    body = (
        "float w; vec3 L = light_disc_direction(int(c.w), c.xyz, a.xyz, a.w, q.x > 0.5, "
        "P.xyz, int(q.y), int(q.z), q.w, w); result = vec4(L, w);"
    )
    out = run_on_gpu(lambda: probe(LIB, body, x))
    L, w = [], []
    for i in range(n):  # per point: k and count are integers that select the pair
        li, wi = light_disc_direction(
            kind[i], center[i], axis[i], radius[i], soft[i], P[i], k[i], count[i], x["q"][i, 3]
        )
        L.append(li)
        w.append(wi)
    L, w = np.array(L), np.array(w)
    far = np.arange(n) >= 200
    assert_matches("disc direction", out[far, :3], L[far])
    assert_matches("disc weight", out[far, 3], w[far], groups=np.round(radius[far], 2))
    assert np.isfinite(out).all()


def test_light_reach_window_matches_its_twin():
    """A light's window (lights_data.glsl) from 1e-3 to 3 reaches, reaches from 1 mm to 1 km,
    no reach (0: whole), the point at the light (the distance guard)."""
    from lucent.reference.lights import light_reach_window

    rng = np.random.default_rng(21)
    n = 12000
    reach = 10.0 ** rng.uniform(-3, 3, n)
    ratio = np.concatenate([rng.uniform(0.0, 3.0, n - 2000), rng.uniform(0.69, 1.01, 2000)])
    light = rng.uniform(-5, 5, (n, 3)) * reach[:, None]
    P = light + unit(rng.normal(size=(n, 3))) * (ratio * reach)[:, None]
    reach_sq = reach * reach
    reach_sq[:500] = 0.0  # reaches everywhere
    P[500:600] = light[500:600]  # at the light
    inputs = {"reach_sq": f32(reach_sq), "light_pos": f32(light), "P": f32(P)}
    body = "  result = vec4(light_reach_window(reach_sq.x, light_pos.xyz, P.xyz));"
    gpu = run_on_gpu(lambda: probe(LIB, body, inputs))[:, 0]
    twin = light_reach_window(inputs["reach_sq"], inputs["light_pos"], inputs["P"])
    assert_matches("light_reach_window", gpu, twin)
    np.testing.assert_array_equal(gpu[:500], 1.0)
    np.testing.assert_array_equal(gpu[500:600], 1.0)  # clamp(r^2 / guard - 1) at the light
    assert ((twin > 0.01) & (twin < 0.99)).sum() > 1000 and (twin == 0.0).sum() > 1000
