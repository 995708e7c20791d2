"""The sweep machinery of the lighting-model tests: the diffuse.glsl / specular.glsl bodies
evaluated on the GPU, their float64 twins (lucent.reference.diffuse / .specular) channel for
channel, and the inputs. Used by blend_tests/render/test_twin_diffuse.py and
test_twin_specular.py; everything but `gpu_results` imports without bpy.

(a) Sweep: a grid over (N.L, N.V, azimuth, parameter set), grazing angles and N.L = 0
    included, axis-aligned (so N.L and N.V are exact in float32 and the discontinuities at
    N.L = 0 and N.V = 0 fall on the same side on the GPU and in the twin) plus a randomly
    rotated copy of the rows with |cos| >= 1e-3. max |GPU - twin| <= 1e-4 * peak per
    (model, parameter set), as in devkit/twin_checks.py.
(b) Stress: >= 10^4 degenerate configurations per model (zero-length and back-facing vectors,
    N.L = 0 exactly, L = -V, H perpendicular to N, extreme parameters), on the GPU and in the
    twin: finite, >= 0, and the documented limit where the formula is undefined.
(c) Invariants: Oren-Nayar sigma = 0 and Minnaert m = 1 are Lambert exactly (GPU too), Ward
    anisotropic with sx = sy is Ward isotropic, Schlick tracks pow, the normalised lobes
    conserve energy (float64 quadrature).

All GPU work of a test file runs in one run_on_gpu call (`gpu_results`, from a module-scoped
fixture), which keeps each file at a few seconds.
"""

import numpy as np

from devkit.twin_checks import assert_matches, f32, rotations, unit
from lucent.reference import diffuse as dif
from lucent.reference import specular as spe

LIB = ("guards.glsl", "diffuse.glsl", "specular.glsl")
DIFFUSE_BODIES = ("diffuse",)
SPECULAR_BODIES = ("lobes", "ward", "normalized")

# Parameter sets of the sweep, index k = 0..3.
PHONG_N = (1.0, 5.0, 50.0, 500.0)  # Phong, Blinn-Phong, Schlick, normalised lobes
WARD_SIGMA = (0.05, 0.15, 0.3, 0.6)
WARD_SXY = ((0.05, 0.2), (0.3, 0.1), (0.2, 0.2), (0.5, 0.8))
ON_SIGMA = (0.0, 0.25, 0.5, 1.0)
MINNAERT_M = (0.0, 0.5, 1.0, 2.7)

# GLSL bodies: inputs N, L, V, T, B (vec4, xyz used), p = (n, sigma, A, B_on), q = (sx, sy, m).
PROLOGUE = "  vec3 n_ = N.xyz, l_ = L.xyz, v_ = V.xyz;\n"
BODIES = {
    "diffuse": PROLOGUE
    + "  result = vec4(diffuse_lambert(dot(n_, l_)), diffuse_oren_nayar(n_, l_, v_, p.z, p.w),"
    "\n    diffuse_minnaert(dot(n_, l_), dot(n_, v_), q.z), diffuse_oren_nayar(n_, l_, v_, 1.0, 0.0));",
    "lobes": PROLOGUE + "  result = vec4(specular_phong(n_, l_, v_, p.x),"
    "\n    specular_blinn_phong(n_, half_vector(l_, v_), p.x), specular_schlick(n_, l_, v_, p.x),"
    "\n    specular_blinn_phong(n_, 0.37 * (l_ + v_), p.x));",
    "ward": PROLOGUE + "  result = vec4(specular_ward_iso(n_, l_, v_, p.y),"
    "\n    specular_ward_aniso(n_, l_, v_, T.xyz, B.xyz, q.x, q.y),"
    "\n    specular_ward_aniso_fast(n_, l_, v_, T.xyz, B.xyz, q.x, q.y),"
    "\n    specular_ward_aniso(n_, l_, v_, T.xyz, B.xyz, p.y, p.y));",
    "normalized": PROLOGUE + "  vec3 t_, b_;\n  anisotropy_frame(n_, T.xyz, t_, b_);\n"
    "  result = vec4(specular_phong_normalized(n_, l_, v_, p.x),"
    "\n    specular_blinn_phong_normalized(n_, half_vector(l_, v_), l_, p.x),"
    "\n    dot(t_, B.xyz), length(b_));",
}


def twins(inp):
    """{body name: (points, 4)} from the float64 twins, channel for channel like BODIES."""
    N, L, V, T, B = (inp[c][:, :3] for c in "NLVTB")
    p, q = inp["p"], inp["q"]
    NoL, NoV = np.sum(N * L, axis=1), np.sum(N * V, axis=1)
    t, b = spe.anisotropy_frame(N, T)
    return {
        "diffuse": np.stack(
            [
                dif.diffuse_lambert(NoL),
                dif.diffuse_oren_nayar(N, L, V, p[:, 2], p[:, 3]),
                dif.diffuse_minnaert(NoL, NoV, q[:, 2]),
                dif.diffuse_oren_nayar(N, L, V, 1.0, 0.0),
            ],
            axis=1,
        ),
        "lobes": np.stack(
            [
                spe.specular_phong(N, L, V, p[:, 0]),
                spe.specular_blinn_phong(N, spe.half_vector(L, V), p[:, 0]),
                spe.specular_schlick(N, L, V, p[:, 0]),
                spe.specular_blinn_phong(N, 0.37 * (L + V), p[:, 0]),
            ],
            axis=1,
        ),
        "ward": np.stack(
            [
                spe.specular_ward_iso(N, L, V, p[:, 1]),
                spe.specular_ward_aniso(N, L, V, T, B, q[:, 0], q[:, 1]),
                spe.specular_ward_aniso_fast(N, L, V, T, B, q[:, 0], q[:, 1]),
                spe.specular_ward_aniso(N, L, V, T, B, p[:, 1], p[:, 1]),
            ],
            axis=1,
        ),
        "normalized": np.stack(
            [
                spe.specular_phong_normalized(N, L, V, p[:, 0]),
                spe.specular_blinn_phong_normalized(N, spe.half_vector(L, V), L, p[:, 0]),
                np.sum(t * B, axis=1),
                np.linalg.norm(b, axis=1),
            ],
            axis=1,
        ),
    }


CHANNELS = {
    "diffuse": ("lambert", "oren_nayar", "minnaert", "oren_nayar sigma=0"),
    "lobes": ("phong", "blinn_phong", "schlick", "blinn_phong (short H)"),
    "ward": ("ward_iso", "ward_aniso", "ward_aniso_fast", "ward_aniso sx=sy"),
    "normalized": ("phong_normalized", "blinn_phong_normalized", "frame T.B", "frame |B|"),
}


def _pack(N, L, V, T, B, p, q):
    n = len(N)
    pad = lambda a: np.concatenate([a, np.zeros((n, 1))], axis=1)  # noqa: E731
    return {
        "N": f32(pad(N)),
        "L": f32(pad(L)),
        "V": f32(pad(V)),
        "T": f32(pad(T)),
        "B": f32(pad(B)),
        "p": f32(p),
        "q": f32(q),
    }


def _params(k):
    """(points, 4) p and q for parameter-set indices k."""
    A, Bo = dif.oren_nayar_ab(np.array(ON_SIGMA))
    p = np.stack([np.take(PHONG_N, k), np.take(WARD_SIGMA, k), A[k], Bo[k]], axis=1)
    sxy = np.array(WARD_SXY)[k]
    q = np.stack([sxy[:, 0], sxy[:, 1], np.take(MINNAERT_M, k), np.zeros(len(k))], axis=1)
    return p, q


COSINES = np.array(
    [-0.3, -1e-6, 0.0, 1e-7, 1e-5, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.3]
    + [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999, 1.0]
)


def sweep_inputs():
    """Grid over (N.L, N.V, azimuth, k); returns (inputs, k)."""
    rng = np.random.default_rng(20)
    phi = np.linspace(0.0, 2 * np.pi, 13)[:-1]
    ci, cr, ph, k = (a.ravel() for a in np.meshgrid(COSINES, COSINES, phi, np.arange(4)))
    si, sr = np.sqrt(1 - ci**2), np.sqrt(1 - cr**2)
    N = np.tile([0.0, 0.0, 1.0], (len(ci), 1))
    L = np.stack([si, np.zeros_like(si), ci], axis=1)
    V = np.stack([sr * np.cos(ph), sr * np.sin(ph), cr], axis=1)
    # Rotated copy away from the N.L = 0 and N.V = 0 discontinuities.
    sel = (np.abs(ci) >= 1e-3) & (np.abs(cr) >= 1e-3)
    rot = rotations(rng, sel.sum())
    turn = lambda a: np.einsum("nij,nj->ni", rot, a[sel])  # noqa: E731
    N, L, V = (np.concatenate([a, turn(a)]) for a in (N, L, V))
    k = np.concatenate([k, k[sel]])
    direction = unit(rng.normal(size=(len(k), 3)))
    T, B = spe.anisotropy_frame(N, direction)
    p, q = _params(k)
    inp = _pack(N, L, V, T, B, p, q)
    # `T` doubles as the anisotropy direction for the frame channel of "normalized".
    return inp, k


def stress_inputs():
    """Degenerate (N, L, V) configurations x extreme parameters; returns (inputs, zero_mask).

    zero_mask marks the configurations whose documented limit is 0 for every L,V model:
    a zero-length vector, N.L <= 0 or N.V <= 0 (exactly representable), L = -V."""
    rng = np.random.default_rng(21)
    m = 400
    rand = lambda: unit(rng.normal(size=(m, 3)))  # noqa: E731
    z = np.zeros((m, 3))
    up = np.tile([0.0, 0.0, 1.0], (m, 1))
    a = rng.uniform(0, 2 * np.pi, m)
    flat = np.stack([np.cos(a), np.sin(a), np.zeros(m)], axis=1)  # N.L = 0 exactly with `up`
    g = rng.choice([1e-7, 1e-20, 1e-30], m)
    graze = np.stack([np.sqrt(1 - g**2) * np.cos(a), np.sqrt(1 - g**2) * np.sin(a), g], axis=1)
    up_rand = unit(rand() * [1, 1, 0.2] + [0, 0, 1])  # in front of `up`
    mirror = up_rand * [-1, -1, 1]  # R.V = 1: the lobe's peak
    down = up_rand * [1, 1, -1]
    # (N, L, V, limit is 0)
    cases = [
        (rand(), rand(), rand(), None),  # generic, half back-facing
        (z, rand(), rand(), True),
        (up, z, up_rand, True),
        (up, up_rand, z, True),
        (z, z, z, True),
        (up, flat, up_rand, True),
        (up, up_rand, flat, True),
        (up, flat, -flat, True),  # L = -V in the tangent plane: H = 0 and N.L = 0
        (up, up_rand, -up_rand, True),  # L = -V
        (up, down, up_rand, True),
        (up, up_rand, down, True),
        (up, graze, up_rand, False),
        (up, up_rand, graze, False),
        (up, graze, graze * [-1, -1, 1], False),  # both grazing, mirror
        (up, up, up, False),
        (up, up_rand, mirror, False),
        (up, up_rand, up, False),
        (up, flat, flat, True),  # H = L = V in the tangent plane: H perpendicular to N
    ]
    N, L, V = (np.concatenate([c[i] for c in cases]) for i in range(3))
    limit = np.concatenate([np.full(m, bool(c[3])) for c in cases])
    T, B = spe.anisotropy_frame(N, rand().repeat(len(cases), axis=0)[: len(N)])
    exps = np.array([0.0, 1e-3, 0.5, 1.0, 2.0, 10.0, 100.0, 1e3, 1e4, -1.0])
    rough = np.array([0.0, 1e-5, 1e-4, 1e-3, 0.01, 0.1, 0.5, 1.0, 3.0, 10.0])
    aniso = np.array([1e-4, 1e-3, 1e-2, 0.1, 1.0, 1e-4, 1.0, 0.3, 1e-4, 0.05])
    aniso_y = np.array([1e-4, 1.0, 1e-2, 1e-4, 1.0, 0.3, 1e-4, 0.3, 0.5, 1e-3])
    mm = np.array([0.0, 0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, -0.5])
    A, Bo = dif.oren_nayar_ab(rough)
    P = len(exps)
    rep = lambda x: np.repeat(x, P, axis=0)  # noqa: E731
    til = lambda x: np.tile(x, len(N))  # noqa: E731
    p = np.stack([til(exps), til(rough), til(A), til(Bo)], axis=1)
    q = np.stack([til(aniso), til(aniso_y), til(mm), np.zeros(P * len(N))], axis=1)
    return _pack(rep(N), rep(L), rep(V), rep(T), rep(B), p, q), rep(limit)


def gpu_results(bodies):
    """The `bodies` (names of BODIES) on the GPU over the sweep and the stress inputs, in one
    run_on_gpu call: {"sweep": (inputs, k, {body: out}), "stress": (inputs, limit, {...})}."""
    from devkit.gpu_probe import probe, run_on_gpu

    sweep, k = sweep_inputs()
    stress, limit = stress_inputs()
    out = run_on_gpu(
        lambda: {
            which: {name: probe(LIB, BODIES[name], inputs) for name in bodies}
            for which, inputs in (("sweep", sweep), ("stress", stress))
        }
    )
    return {"sweep": (sweep, k, out["sweep"]), "stress": (stress, limit, out["stress"])}


def assert_sweep_covers_what_it_claims(results):
    inp, k, _ = results["sweep"]
    assert len(k) >= 10**4
    NoL = np.sum(inp["N"] * inp["L"], axis=1)
    assert (NoL == 0).sum() > 100 and ((NoL > 0) & (NoL <= 1e-5)).sum() > 100


def assert_gpu_matches_twin(results, body):
    """(a): max |GPU - twin| <= TOL * peak per (channel, parameter set) of `body`."""
    inp, k, out = results["sweep"]
    gpu_out, twin = out[body].astype(np.float64), twins(inp)[body]
    for c, label in enumerate(CHANNELS[body]):
        assert_matches(label, gpu_out[:, c], twin[:, c], groups=k)


def assert_stress_finite_nonnegative_and_limits(results, bodies):
    """(b) for `bodies`: GPU and twin finite, >= 0, and 0 at the documented limit points."""
    inp, limit, out = results["stress"]
    assert len(limit) >= 10**4
    twin = twins(inp)
    for body in bodies:
        labels = CHANNELS[body]
        for c, label in enumerate(labels[:2] if body == "normalized" else labels):
            for side, values in (("GPU", out[body][:, c]), ("twin", twin[body][:, c])):
                assert np.isfinite(values).all(), f"{label} {side}: not finite"
                assert (values >= 0).all(), f"{label} {side}: negative"
                if label != "lambert" and not label.startswith("blinn_phong"):
                    bad = values[limit] != 0
                    assert not bad.any(), f"{label} {side}: {bad.sum()} limit points not 0"
    return inp, limit, out, twin
