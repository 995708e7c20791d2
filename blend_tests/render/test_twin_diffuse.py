"""shaders/lighting/diffuse.glsl on the GPU against its float64 twin (lucent.reference.diffuse):
diffuse_lambert on >= 10^4 points (grazing light, N.L = 0 exactly), and the diffuse models
(Lambert, Oren-Nayar, Minnaert) over devkit.model_sweeps' sweep and stress inputs, with the
invariants that need the GPU (Oren-Nayar sigma = 0 and Minnaert m = 1 are Lambert exactly).

Tolerance and method: see devkit/twin_checks.py and devkit/model_sweeps.py. The twin's own
maths (energy conservation, Oren-Nayar A and B): blend_tests/unit/test_reference_diffuse.py.
"""

import numpy as np
import pytest

from devkit import model_sweeps as ms
from devkit.gpu_probe import probe
from devkit.twin_checks import assert_matches, f32, unit
from lucent.core.variant import SURFACE_FRAGMENT_LIBRARY
from lucent.reference import diffuse as dif
from lucent.reference.diffuse import diffuse_lambert

LIB = SURFACE_FRAGMENT_LIBRARY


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


# -- the diffuse models over the sweep and stress inputs (devkit.model_sweeps) ---------------


@pytest.fixture(scope="module")
def gpu_results():
    return ms.gpu_results(ms.DIFFUSE_BODIES)


def test_sweep_covers_what_it_claims(gpu_results):
    ms.assert_sweep_covers_what_it_claims(gpu_results)


@pytest.mark.parametrize("body", list(ms.DIFFUSE_BODIES))
def test_gpu_matches_twin(gpu_results, body):
    ms.assert_gpu_matches_twin(gpu_results, body)


def test_stress_finite_nonnegative_and_limits(gpu_results):
    ms.assert_stress_finite_nonnegative_and_limits(gpu_results, ms.DIFFUSE_BODIES)


def test_oren_nayar_sigma0_and_minnaert_m1_are_lambert_exactly(gpu_results):
    for which in ("sweep", "stress"):
        inp, _, out = gpu_results[which]
        N, L, V = (inp[c][:, :3] for c in "NLV")
        lit = np.sum(N * V, axis=1) > 0  # V-dependent terms are 0 for a back-facing viewer
        d = out["diffuse"]
        np.testing.assert_array_equal(d[lit, 3], d[lit, 0])  # GPU, float32, exactly
        t = ms.twins(inp)["diffuse"]
        np.testing.assert_array_equal(t[lit, 3], t[lit, 0])
        NoL, NoV = np.sum(N * L, axis=1), np.sum(N * V, axis=1)
        np.testing.assert_array_equal(
            dif.diffuse_minnaert(NoL, NoV, 1.0)[lit], dif.diffuse_lambert(NoL)[lit]
        )
        m1 = lit & (inp["q"][:, 2] == 1.0)
        assert m1.sum() > 1000
        np.testing.assert_array_equal(d[m1, 2], d[m1, 0])
        np.testing.assert_array_equal(t[m1, 2], t[m1, 0])
