"""The diffuse twin (lucent.reference.diffuse) on its own: Lambert conserves energy, the
Oren-Nayar A and B coefficients. No bpy, no GPU (blend_tests/render/test_twin_diffuse.py
compares it with the GPU)."""

import math

import numpy as np
import pytest

from lucent.reference import diffuse as dif
from lucent.reference.diffuse import diffuse_lambert


def test_diffuse_lambert_twin_conserves_energy():
    """Integral over the hemisphere of f cos = 1 for f = 1/pi (a white Lambert surface
    under uniform radiance A reflects A), and nothing from below."""
    m = 200000
    theta = (np.arange(m) + 0.5) * (math.pi / m)  # the whole sphere, midpoint rule
    integral = 2 * math.pi * np.sum(diffuse_lambert(np.cos(theta)) * np.sin(theta)) * (math.pi / m)
    assert integral == pytest.approx(1.0, abs=1e-9)
    np.testing.assert_array_equal(diffuse_lambert([-1.0, -1e-30, 0.0, -0.0]), 0.0)
    assert diffuse_lambert(1.0) == pytest.approx(1.0 / math.pi, rel=1e-15)


def test_oren_nayar_ab():
    assert dif.oren_nayar_ab(0.0) == (1.0, 0.0)
    A, B = dif.oren_nayar_ab(0.3)
    assert A == pytest.approx(1 - 0.5 * 0.09 / 0.42) and B == pytest.approx(0.45 * 0.09 / 0.18)
    A, B = dif.oren_nayar_ab(np.array([0.0, 1e3]))
    np.testing.assert_allclose(A, [1.0, 0.5], atol=1e-6)
    np.testing.assert_allclose(B, [0.0, 0.45], atol=1e-6)
