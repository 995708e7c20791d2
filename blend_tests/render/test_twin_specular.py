"""shaders/lighting/specular.glsl on the GPU against its float64 twin
(lucent.reference.specular): the lobes (Phong, Blinn-Phong, Schlick), Ward isotropic and
anisotropic (exact and fast), the normalised lobes and the anisotropy frame, over
devkit.model_sweeps' sweep and stress inputs, with the invariants that need the GPU (the
documented limits of the lobes, Ward anisotropic with sx = sy is Ward isotropic).

Tolerance and method: see devkit/twin_checks.py and devkit/model_sweeps.py. The twin's own
maths (Ward's fast exponent, Schlick vs pow, energy conservation of the normalised lobes):
blend_tests/unit/test_reference_specular.py.
"""

import numpy as np
import pytest

from devkit import model_sweeps as ms
from devkit.twin_checks import TOL, unit
from lucent.reference import specular as spe


@pytest.fixture(scope="module")
def gpu_results():
    return ms.gpu_results(ms.SPECULAR_BODIES)


# -- (a) GPU vs twin ------------------------------------------------------------------------


def test_sweep_covers_what_it_claims(gpu_results):
    ms.assert_sweep_covers_what_it_claims(gpu_results)


@pytest.mark.parametrize("body", list(ms.SPECULAR_BODIES))
def test_gpu_matches_twin(gpu_results, body):
    ms.assert_gpu_matches_twin(gpu_results, body)


# -- (b) stress -----------------------------------------------------------------------------


def test_stress_finite_nonnegative_and_limits(gpu_results):
    _, _, out, twin = ms.assert_stress_finite_nonnegative_and_limits(
        gpu_results, ms.SPECULAR_BODIES
    )
    # The thesis lobes are in [0, 1].
    for c in range(4):
        assert out["lobes"][:, c].max() <= 1.0 and twin["lobes"][:, c].max() <= 1.0


def test_stress_documented_limits_of_the_lobes(gpu_results):
    """H = 0 or N.H <= 0: 0; exponent 0 with N.H > 0 (or R.V > 0): exactly 1; n < 0 is 0."""
    up = np.array([[0.0, 0.0, 1.0]] * 6)
    H = np.array([[0, 0, 0], [1, 0, 0], [0.6, 0, -0.8], [0, 0, 3.0], [0, 0, 1e-9], [0.6, 0, 0.8]])
    for n in (0.0, -2.0):
        got = spe.specular_blinn_phong(up, H, n)
        np.testing.assert_array_equal(got, [0, 0, 0, 1, 1, 1])
    np.testing.assert_array_equal(spe.half_vector([[1.0, 0, 0]], [[-1.0, 0, 0]]), 0.0)
    # Below safe_normalize's LUCENT_MIN_LEN_SQ an H is zero: 0.
    assert spe.specular_blinn_phong(up[:1], [[0, 0, 1e-15]], 0.0)[0] == 0.0
    # On the GPU: the stress rows with exponent 0 and the lobe's peak (up, up, up) give 1.
    inp, _, out = gpu_results["stress"]
    peak = (
        (inp["L"][:, 2] == 1)
        & (inp["V"][:, 2] == 1)
        & (inp["N"][:, 2] == 1)
        & (inp["p"][:, 0] <= 0)
    )
    assert peak.sum() >= 2
    np.testing.assert_array_equal(out["lobes"][peak, :3], 1.0)


# -- (c) invariants -------------------------------------------------------------------------


def test_ward_aniso_equal_roughness_is_iso(gpu_results):
    inp, k, out = gpu_results["sweep"]
    w = out["ward"].astype(np.float64)
    t = ms.twins(inp)["ward"]
    # Twin, with an orthonormal float64 frame: equal to rounding.
    N, L, V = (inp[c][:, :3] for c in "NLV")
    N = unit(N)
    T, B = spe.anisotropy_frame(N, inp["T"][:, :3])
    sigma = inp["p"][:, 1]
    np.testing.assert_allclose(
        spe.specular_ward_aniso(N, L, V, T, B, sigma, sigma),
        spe.specular_ward_iso(N, L, V, sigma),
        rtol=1e-9,
        atol=1e-300,
    )
    # GPU, with the float32-rounded frame.
    for g in range(4):
        m = k == g
        assert np.abs(w[m, 3] - w[m, 0]).max() <= TOL * np.abs(t[m, 0]).max()
