"""The GLSL light functions against their float64 NumPy twins (lucent.reference), and the twins
against closed forms.

GPU tests compile the renderer's own fragment library (SURFACE_FRAGMENT_LIBRARY, the same files
in the same order) with gpu_probe and evaluate each function on >= 10^4 points, edge cases
included. The twin is evaluated on the float32-rounded inputs the GPU receives, so only the
GPU's own arithmetic separates the two.

Tolerance: max |GPU - twin| <= 1e-4 * (peak |twin| of the sweep group). The GPU works in
float32 (unit roundoff 6e-8) and a function here chains a few dozen operations, so float32
alone gives ~1e-6 of the peak; 1e-4 leaves that a 100x margin while any modelling error (a
wrong constant or guard, a missing factor, a swapped branch, a wrong frame convention) shows
up at >= 1e-3. Relative to the peak, not per point, because float32 cancellation makes
per-point relative errors large where a value crosses 0 (cone edges, grazing angles). Sweeps
are grouped (by light kind, distance decade, radius, ...) so that a group's peak is within
~100x of its values: the 1e8 W/m^2 at a light's centre never loosens the check at 10 m.
"""

import math

import numpy as np
import pytest

from devkit.gpu_probe import probe, run_on_gpu
from devkit.sweeps import rotations, unit
from lucent.core.light_block import KIND_CODES
from lucent.core.light_units import radiometric_intensity, spot_cone
from lucent.core.shader_library import shader_dir
from lucent.core.shader_variants import SURFACE_FRAGMENT_LIBRARY
from lucent.reference import guards
from lucent.reference.diffuse import diffuse_lambert
from lucent.reference.guards import safe_normalize
from lucent.reference.lights import LIGHT_AREA, LIGHT_SPOT, light_sample, spot_attenuation
from lucent.reference.texture_sampling import texture_linear_repeat

TOL = 1e-4  # of the group's peak; see the module docstring
LIB = SURFACE_FRAGMENT_LIBRARY
KIND_NAMES = {code: kind for kind, code in KIND_CODES.items()}
MEASURED = {}  # label -> worst max|GPU - twin| / peak over its groups (printed with -s)


def f32(a) -> np.ndarray:
    """The values the GPU receives, back in float64."""
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def assert_matches(label, gpu_out, twin, groups=None, either=None):
    """max |GPU - twin| <= TOL * peak per group; all finite.

    either: optional (mask, alternative) for points on a hard discontinuity (a spot edge with
    blend 0) where float32 may land on either side: there the GPU may match `alternative`.
    """
    gpu_out = np.asarray(gpu_out, dtype=np.float64)
    twin = np.asarray(twin, dtype=np.float64)
    assert gpu_out.shape == twin.shape
    assert np.isfinite(twin).all(), f"{label}: the twin is not finite"
    assert np.isfinite(gpu_out).all(), f"{label}: the GPU is not finite"
    err = np.abs(gpu_out - twin).reshape(len(twin), -1).max(axis=1)
    if either is not None:
        mask, alternative = either
        alt_err = np.abs(gpu_out - alternative).reshape(len(twin), -1).max(axis=1)
        err = np.where(mask, np.minimum(err, alt_err), err)
    groups = np.zeros(len(twin), dtype=int) if groups is None else np.asarray(groups)
    worst = 0.0
    for g in np.unique(groups):
        m = groups == g
        peak = np.abs(twin[m]).max()
        e = err[m].max()
        assert (
            e <= TOL * peak + 1e-37
        ), f"{label} [{g}]: max |GPU - twin| = {e:.3g} > {TOL:g} * peak {peak:.3g}"
        if peak > 0:
            worst = max(worst, e / peak)
    MEASURED[label] = worst
    print(f"\n{label}: {len(twin)} points, worst max|GPU - twin| / peak = {worst:.3g}")
    return worst


def cone_direction(theta, phi):
    """Unit vector at angle theta from -Z (a light's axis in its local frame)."""
    return np.stack(
        [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), -np.cos(theta)], axis=-1
    )


def smoothstep01(x):
    """Cycles' smoothstep(0, 1, x) (util/math_base.h): clamped Hermite."""
    t = np.clip(x, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


# -- guards ---------------------------------------------------------------------------------


def test_guards_py_parses_the_values_in_guards_glsl():
    text = (shader_dir() / "guards.glsl").read_text()
    by_hand = {}
    for line in text.splitlines():
        tokens = line.split()
        if tokens[:1] == ["#define"] and tokens[1].startswith("LUCENT_"):
            by_hand[tokens[1]] = float(tokens[2].rstrip("fF"))
    assert set(by_hand) >= {"LUCENT_MIN_DIST_SQ", "LUCENT_MIN_LEN_SQ", "LUCENT_PI"}
    assert guards.DEFINES == by_hand
    assert guards.MIN_DIST_SQ == by_hand["LUCENT_MIN_DIST_SQ"]
    assert guards.MIN_LEN_SQ == by_hand["LUCENT_MIN_LEN_SQ"]
    assert guards.PI == pytest.approx(math.pi, abs=1e-15)
    # Editing the file changes what the twins use.
    edited = text.replace(
        f"LUCENT_MIN_DIST_SQ {text.split('LUCENT_MIN_DIST_SQ ')[1].split()[0]}",
        "LUCENT_MIN_DIST_SQ 2.5e-6",
    )
    assert guards.parse_defines(edited)["LUCENT_MIN_DIST_SQ"] == 2.5e-6


def test_parse_defines_on_synthetic_glsl():
    text = (
        "/* comment */\n"
        "#define LUCENT_A 1e-8\n"
        "  #  define LUCENT_B 2.5f // trailing\n"
        "#define LUCENT_C (3)  /* paren */\n"
        "#define LUCENT_D -.5E+2\n"
        "#define LUCENT_SQ(x) ((x) * (x))\n"  # function-like: not a constant
        "#define LUCENT_E LUCENT_A\n"  # not a number
        "#define OTHER_F 7\n"
        "float LUCENT_G = 1.0;\n"
    )
    parsed = guards.parse_defines(text)
    assert parsed == {"LUCENT_A": 1e-8, "LUCENT_B": 2.5, "LUCENT_C": 3, "LUCENT_D": -50.0}
    assert isinstance(parsed["LUCENT_C"], int)
    assert guards.parse_defines(text, prefix="OTHER_") == {"OTHER_F": 7}
    with pytest.raises(ValueError, match="twice"):
        guards.parse_defines("#define LUCENT_A 1\n#define LUCENT_A 2\n")


def test_every_guard_is_explained_where_defined():
    """Project rule: a numerical guard has a comment right above its #define (mathematical
    constants excepted)."""
    lines = (shader_dir() / "guards.glsl").read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("#define LUCENT_") and line.split()[1] not in {"LUCENT_PI"}:
            above = next(p.strip() for p in reversed(lines[:i]) if p.strip())
            assert above.endswith("*/") or above.startswith("//"), line


def test_kind_codes_are_the_glsl_ones():
    from lucent.reference.lights import KINDS

    assert KINDS == {f"LIGHT_{kind}": code for kind, code in KIND_CODES.items()}


def test_gpu_sees_the_parsed_guard_values():
    out = probe(
        LIB,
        "result = vec4(LUCENT_MIN_DIST_SQ, LUCENT_MIN_LEN_SQ, LUCENT_PI, float(LIGHT_AREA));",
        {"unused": np.zeros(1)},
    )[0]
    expected = [guards.MIN_DIST_SQ, guards.MIN_LEN_SQ, guards.PI, LIGHT_AREA]
    np.testing.assert_array_equal(out, np.array(expected, dtype=np.float32))


# -- safe_normalize -------------------------------------------------------------------------


def _normalize_sweep():
    rng = np.random.default_rng(1)
    dirs = unit(rng.normal(size=(12000, 3)))
    length = np.empty(12000)
    length[:6000] = 10.0 ** rng.uniform(-9.8, 6.0, 6000)  # |v|^2 > guard: unit result
    length[6000:9000] = 10.0 ** rng.uniform(-15.0, -10.2, 3000)  # below: zero
    # Just either side of the guard |v|^2 = LUCENT_MIN_LEN_SQ (1%: far beyond float32 error).
    edge = math.sqrt(guards.MIN_LEN_SQ)
    length[9000:10000] = edge * math.sqrt(1.01)
    length[10000:11000] = edge * math.sqrt(0.99)
    length[11000:] = 1.0
    v = dirs * length[:, None]
    special = [
        (0.0, 0.0, 0.0),
        (-0.0, -0.0, -0.0),
        (1.0, 0.0, 0.0),
        (0.0, -1.0, 0.0),
        (0.0, 0.0, 1e-30),  # squares underflow float32 to 0: zero in both
        (1e-12, -1e-12, 1e-12),
        (1e6, 1e-6, 0.0),
    ]
    return f32(np.concatenate([v, special]))


def test_safe_normalize_gpu_matches_twin():
    v = _normalize_sweep()
    gpu_out = probe(LIB, "result = vec4(safe_normalize(v.xyz), 0.0);", {"v": v})[:, :3]
    twin = safe_normalize(v)
    zero = np.sum(v * v, axis=1) <= guards.MIN_LEN_SQ
    assert 3000 < zero.sum() < 6000
    assert_matches("safe_normalize", gpu_out, twin, groups=np.where(zero, "zero", "unit"))
    np.testing.assert_array_equal(gpu_out[zero], 0.0)
    np.testing.assert_allclose(np.linalg.norm(gpu_out[~zero], axis=1), 1.0, atol=1e-6)


def test_safe_normalize_twin_closed_form():
    v = np.array([[3.0, 4.0, 0.0], [0.0, 0.0, -2e-9], [1e-11, 0.0, 0.0], [0.0, 0.0, 0.0]])
    out = safe_normalize(v)
    np.testing.assert_allclose(out[0], [0.6, 0.8, 0.0], rtol=1e-15)
    np.testing.assert_allclose(out[1], [0.0, 0.0, -1.0], rtol=1e-15)
    np.testing.assert_array_equal(out[2:], 0.0)  # |v|^2 = 1e-22 <= guard, and exactly 0
    # The result is v's direction wherever it is not zero.
    rng = np.random.default_rng(0)
    w = rng.normal(size=(1000, 3)) * 10.0 ** rng.uniform(-9, 9, (1000, 1))
    np.testing.assert_allclose(safe_normalize(w) * np.linalg.norm(w, axis=1)[:, None], w)


# -- spot_attenuation -----------------------------------------------------------------------

SPOT_SIZES_DEG = (30.0, 45.0, 60.0, 90.0, 120.0, 150.0, 180.0)
SPOT_BLENDS = (0.0, 0.25, 0.5, 1.0)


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


def test_spot_attenuation_twin_is_cycles_smoothstep():
    """Cycles: smoothstep(0, 1, (cos(angle) - cos(size/2)) / ((1 - cos(size/2)) * blend)),
    zero outside the cone, no cos(angle) factor; the angle built here by trigonometry."""
    rng = np.random.default_rng(4)
    for size in SPOT_SIZES_DEG:
        for blend in SPOT_BLENDS:
            cos_half, smooth = spot_cone(math.radians(size), blend)
            theta = rng.uniform(0.0, math.pi, 2000)
            local = cone_direction(theta, rng.uniform(0, 2 * math.pi, 2000)) * 3.7
            got = spot_attenuation(local, cos_half, smooth)
            half = 0.5 * math.radians(size)
            if blend == 0.0:
                expected = (theta < half).astype(float)
            else:
                x = (np.cos(theta) - math.cos(half)) / ((1.0 - math.cos(half)) * blend)
                expected = np.where(theta < half, smoothstep01(x), 0.0)
            np.testing.assert_allclose(got, expected, atol=1e-12, err_msg=f"{size} {blend}")
    # On the axis the spot is full, at the light (zero vector) it is off, not NaN.
    assert spot_attenuation([0.0, 0.0, -1.0], *spot_cone(math.radians(45), 1.0)) == 1.0
    assert spot_attenuation([0.0, 0.0, 0.0], *spot_cone(math.radians(180), 1.0)) == 0.0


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


def _point_light_case(rng, n, power):
    light = rng.uniform(-2, 2, (n, 3))
    d = 10.0 ** rng.uniform(-3, 3, n)
    direction = unit(rng.normal(size=(n, 3)))
    P = light + direction * d[:, None]
    intensity = radiometric_intensity("POINT", (1.0, 0.5, 2.0), power)
    return light, d, direction, P, intensity


def _sample(kind, light, P, intensity, axis=(0, 0, -1), soft=0.0, shape=(-1, 0), frame=None):
    frame = np.eye(3) if frame is None else frame
    return light_sample(kind, light, axis, soft, intensity, shape, frame, P)


def test_point_light_twin_is_inverse_square():
    """E = P / (4 pi d^2) at normal incidence; with a soft radius, P / (4 pi (d^2 + r^2))."""
    rng = np.random.default_rng(6)
    power, color = 250.0, np.array([1.0, 0.5, 2.0])
    light, d, direction, P, intensity = _point_light_case(rng, 1000, power)
    for r in (0.0, 0.1, 1.0):
        s = _sample(KIND_CODES["POINT"], light, P, intensity, soft=r * r)
        expected = power * color / (4 * math.pi * (d * d + r * r))[:, None]
        np.testing.assert_allclose(s.irradiance, expected, rtol=1e-12)
        np.testing.assert_allclose(s.L, -direction, atol=1e-12)
    # Inside the guard: finite, the clamped value, and no direction.
    s = _sample(KIND_CODES["POINT"], light[:1], light[:1], intensity)
    np.testing.assert_allclose(s.irradiance, intensity[None] / guards.MIN_DIST_SQ, rtol=1e-15)
    np.testing.assert_array_equal(s.L, 0.0)


def test_sun_twin_is_constant_irradiance():
    axis = unit(np.array([[0.3, -0.2, -1.0]]))
    s = _sample(
        KIND_CODES["SUN"], np.zeros(3), np.array([[5.0, 1.0, -2.0]]), [3.0, 3.0, 3.0], axis=axis
    )
    np.testing.assert_allclose(s.irradiance, [[3.0, 3.0, 3.0]])
    np.testing.assert_allclose(s.L, -axis)


def test_area_light_twin_is_a_lambertian_point():
    """E = (P / pi) cos(theta) / d^2 in front of the emitter, 0 behind it."""
    rng = np.random.default_rng(7)
    power, n = 80.0, 2000
    rot = rotations(rng, n)
    axis = -rot[:, :, 2]
    theta = rng.uniform(0.0, math.pi, n)
    d = 10.0 ** rng.uniform(-2, 2, n)
    offset = np.einsum("nij,nj->ni", rot, cone_direction(theta, rng.uniform(0, 6.3, n)))
    P = offset * d[:, None]
    intensity = radiometric_intensity("AREA", (1.0, 1.0, 1.0), power)
    s = _sample(KIND_CODES["AREA"], np.zeros(3), P, intensity, axis=axis)
    expected = power / math.pi * np.maximum(np.cos(theta), 0.0) / d**2
    np.testing.assert_allclose(s.irradiance[:, 0], expected, rtol=1e-10, atol=1e-12)


def test_spot_light_twin_is_masked_point_light():
    """E = P / (4 pi d^2) * Cycles' smoothstep of the angle to the axis (uniform scale)."""
    rng = np.random.default_rng(8)
    power, n = 120.0, 3000
    intensity = radiometric_intensity("SPOT", (1.0, 1.0, 1.0), power)
    rot = rotations(rng, n)
    for size in (30.0, 90.0, 180.0):
        for blend in (0.0, 0.3, 1.0):
            cos_half, smooth = spot_cone(math.radians(size), blend)
            theta = rng.uniform(0.0, math.pi, n)
            d = 10.0 ** rng.uniform(-1, 1, n)
            local = cone_direction(theta, rng.uniform(0, 6.3, n))
            P = np.einsum("nij,nj->ni", rot, local) * d[:, None]
            s = _sample(
                KIND_CODES["SPOT"],
                np.zeros(3),
                P,
                intensity,
                axis=-rot[:, :, 2],
                shape=(cos_half, smooth),
                frame=np.swapaxes(rot, 1, 2),
            )
            half = math.radians(size) / 2
            if blend == 0.0:
                mask = (theta < half).astype(float)
            else:
                mask = np.where(
                    theta < half,
                    smoothstep01((np.cos(theta) - math.cos(half)) / ((1 - math.cos(half)) * blend)),
                    0.0,
                )
            expected = power / (4 * math.pi * d**2) * mask
            np.testing.assert_allclose(s.irradiance[:, 0], expected, rtol=1e-10, atol=1e-14)


def test_spot_light_twin_non_uniform_scale_is_an_elliptic_cone():
    """A spot scaled (sx, sy, sz) has its edge where tan(angle) = tan(size/2) * sx / sz along
    local x (sy along y), as in Cycles; the falloff still uses the world distance."""
    sx, sy, sz = 2.0, 0.5, 1.5
    size = math.radians(40.0)
    cos_half, smooth = spot_cone(size, 0.0)
    rot = rotations(np.random.default_rng(9), 1)[0]
    frame = rot.T / np.array([sx, sy, sz])[:, None]
    intensity = np.ones(3)
    for along, s_axis in ((0, sx), (1, sy)):
        edge = math.atan(math.tan(size / 2) * s_axis / sz)
        for factor, inside in ((0.999, 1.0), (1.001, 0.0)):
            a = edge * factor
            local = np.zeros(3)
            local[along], local[2] = math.sin(a), -math.cos(a)
            d = 2.5
            P = rot @ local * d
            s = _sample(
                KIND_CODES["SPOT"],
                np.zeros(3),
                P[None],
                intensity,
                shape=(cos_half, smooth),
                frame=frame,
            )
            np.testing.assert_allclose(s.irradiance[0], inside / d**2, rtol=1e-12)


# -- diffuse_lambert ------------------------------------------------------------------------


def test_diffuse_lambert_gpu_matches_twin():
    rng = np.random.default_rng(10)
    n = 12000
    N = unit(rng.normal(size=(n, 3)))
    L = unit(rng.normal(size=(n, 3)))
    # Grazing light: at +-1e-7 .. 1e-1 rad from N's tangent plane, and exactly in it.
    graze = slice(4000, 8000)
    tangent = unit(np.cross(N[graze], rng.normal(size=(4000, 3))))
    elev = rng.choice([-1.0, 1.0], 4000) * 10.0 ** rng.uniform(-7, -1, 4000)
    L[graze] = np.cos(elev)[:, None] * tangent + np.sin(elev)[:, None] * N[graze]
    # N.L = 0 exactly (in float32 as well): axis-aligned N, L in the orthogonal plane.
    exact = slice(8000, 9000)
    phi = rng.uniform(0, 2 * np.pi, 1000)
    N[exact] = [0.0, 0.0, 1.0]
    L[exact] = np.stack([np.cos(phi), np.sin(phi), np.zeros(1000)], axis=1)
    N, L = f32(N), f32(L)
    assert np.all(np.sum(N[exact] * L[exact], axis=1) == 0.0)
    nol = f32(
        np.concatenate([np.linspace(-1, 1, n - 8), [0.0, -0.0, 1e-30, -1e-30, 1e-40, 1, -1, 1e-7]])
    )
    out = probe(
        LIB,
        "result = vec4(diffuse_lambert(dot(N.xyz, L.xyz)), diffuse_lambert(nol.x), 0.0, 0.0);",
        {"N": N, "L": L, "nol": nol},
    )
    twin_dot = diffuse_lambert(np.sum(N * L, axis=1))
    assert_matches("diffuse_lambert (N.L from vectors)", out[:, 0], twin_dot)
    assert_matches("diffuse_lambert (N.L sweep)", out[:, 1], diffuse_lambert(nol))
    assert np.all(out >= 0.0)
    np.testing.assert_array_equal(out[exact, 0], 0.0)


def test_diffuse_lambert_twin_conserves_energy():
    """Integral over the hemisphere of f cos = 1 for f = 1/pi (a white Lambert surface
    under uniform radiance A reflects A), and nothing from below."""
    m = 200000
    theta = (np.arange(m) + 0.5) * (math.pi / m)  # the whole sphere, midpoint rule
    integral = 2 * math.pi * np.sum(diffuse_lambert(np.cos(theta)) * np.sin(theta)) * (math.pi / m)
    assert integral == pytest.approx(1.0, abs=1e-9)
    np.testing.assert_array_equal(diffuse_lambert([-1.0, -1e-30, 0.0, -0.0]), 0.0)
    assert diffuse_lambert(1.0) == pytest.approx(1.0 / math.pi, rel=1e-15)


# -- texture_linear_repeat ------------------------------------------------------------------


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


# -- the harness itself ---------------------------------------------------------------------


def test_run_on_gpu_reraises_and_restores_the_scene(scene):
    import bpy

    def fails():
        import gpu

        gpu.state.viewport_get()  # the GPU is usable here
        raise KeyError("from inside the render")

    cameras = len(bpy.data.cameras)
    with pytest.raises(KeyError, match="from inside the render"):
        run_on_gpu(fails)
    assert run_on_gpu(lambda: run_on_gpu(lambda: 42)) == 42  # nested: same context
    assert scene.render.engine == "LUCENT"
    assert (scene.render.resolution_x, scene.render.resolution_y) == (64, 64)
    assert scene.camera is None and len(bpy.data.cameras) == cameras
