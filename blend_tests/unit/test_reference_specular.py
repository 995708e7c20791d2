"""The specular twin (lucent.reference.specular) on its own: Ward's fast exponent against the
exact one, Schlick's rational against pow, and energy conservation of the normalised Phong and
Blinn-Phong lobes (float64 quadrature). No bpy, no GPU
(blend_tests/render/test_twin_specular.py compares it with the GPU)."""

import math

import numpy as np
import pytest

from devkit.twin_checks import MEASURED
from lucent.reference import specular as spe


def test_ward_fast_exponent_ratio():
    """exponent_fast / exponent_exact = 2 cos^2 / (1 + cos) of theta_h (0.98, 0.80, 0.33)."""
    th = np.radians([10.0, 30.0, 60.0])
    delta = np.radians(10.0)  # L and V at theta_h +- delta in the plane of N
    L = np.stack([np.sin(th + delta), np.zeros(3), np.cos(th + delta)], axis=1)
    V = np.stack([-np.sin(th - delta), np.zeros(3), np.cos(th - delta)], axis=1) * [-1, 1, 1]
    N = np.array([[0.0, 0.0, 1.0]] * 3)
    T, B = np.array([[1.0, 0, 0]] * 3), np.array([[0.0, 1, 0]] * 3)
    np.testing.assert_allclose(np.arccos(spe.half_vector(L, V)[:, 2]), th, rtol=1e-12)
    s = 0.5
    norm = spe.ward_normalization(L[:, 2], V[:, 2], s, s)
    exact = -np.log(spe.specular_ward_aniso(N, L, V, T, B, s, s) / norm)
    fast = -np.log(spe.specular_ward_aniso_fast(N, L, V, T, B, s, s) / norm)
    np.testing.assert_allclose(exact, np.tan(th) ** 2 / s**2, rtol=1e-9)
    np.testing.assert_allclose(fast / exact, 2 * np.cos(th) ** 2 / (1 + np.cos(th)), rtol=1e-9)
    np.testing.assert_allclose(fast / exact, [0.977, 0.804, 0.333], atol=2e-3)


def test_schlick_tracks_pow():
    """Schlick 1994's rational matches t^n at t = 0 and 1, is monotone, and stays within 0.21
    of it for 2 <= n <= 1000 (measured: 0.09 at n = 2, 0.18 at 10, 0.20 at 100); its
    half-maximum angle is 7-20 % wider."""
    t = np.linspace(0.0, 1.0, 20001)
    th = np.arccos(t)
    V = np.stack([np.sin(th), np.zeros_like(t), t], axis=1)
    up = np.array([0.0, 0.0, 1.0])
    for n in (2.0, 5.0, 10.0, 50.0, 100.0, 1000.0):
        s = spe.specular_schlick(up, up, V, n)
        p = spe.specular_phong(up, up, V, n)
        np.testing.assert_allclose(p, np.where(t > 0, t**n, 0.0), rtol=1e-12, atol=1e-300)
        assert np.abs(s - p).max() <= 0.21
        assert s[-1] == 1.0 and s[0] == 0.0 and np.all(np.diff(s) >= 0)
        width = th[np.argmin(np.abs(s - 0.5))] / th[np.argmin(np.abs(p - 0.5))]
        assert 1.0 <= width <= 1.25


def _lobe_integral(kind, theta_v, n, m_theta=1200, m_phi=360):
    """Integral over L of the normalised lobe's output (BRDF cos theta_i) for a fixed V at
    theta_v from N, in float64, in polar coordinates around the lobe's axis (the mirror
    direction for Phong; N, via H, for Blinn-Phong: d omega_L = 4 (V.H) d omega_H)."""
    N = np.array([0.0, 0.0, 1.0])
    V = np.array([math.sin(theta_v), 0.0, math.cos(theta_v)])
    width = min(math.pi, math.sqrt(80.0 / max(n, 1.0)))  # cos^n < e^-40 beyond
    u = (np.arange(m_theta) + 0.5) / m_theta
    a = width * u**2  # dense near the lobe's axis
    da = width * 2 * u / m_theta
    ph = (np.arange(m_phi) + 0.5) * (2 * math.pi / m_phi)
    a, ph = np.meshgrid(a, ph, indexing="ij")
    da = da[:, None]
    axis = np.array([-V[0], 0.0, V[2]]) if kind == "phong" else N
    e1 = np.array([axis[2], 0.0, -axis[0]])
    e2 = np.cross(axis, e1)
    D = (
        np.sin(a)[..., None] * (np.cos(ph)[..., None] * e1 + np.sin(ph)[..., None] * e2)
        + np.cos(a)[..., None] * axis
    )
    dw = np.sin(a) * da * (2 * math.pi / m_phi)
    if kind == "phong":
        f = spe.specular_phong_normalized(N, D, V, n)
    else:
        VoH = D @ V
        L = 2 * VoH[..., None] * D - V
        f = np.where(VoH > 0, spe.specular_blinn_phong_normalized(N, D, L, n), 0.0)
        dw = dw * 4 * np.maximum(VoH, 0.0)
    return float(np.sum(f * dw))


def test_normalised_lobes_conserve_energy():
    """Directional albedo <= 1 for every view angle and exponent, and exactly 1 at normal
    incidence, for normalised Phong and Blinn-Phong (the exact Blinn-Phong factor; the common
    (n+8)/(8 pi) approximation gave 1.0748 at n = 10 here)."""
    results = {}
    for kind in ("phong", "blinn"):
        for n in (0.0, 1.0, 10.0, 100.0, 1e3, 1e4):
            for deg in (0.0, 30.0, 60.0, 85.0, 89.9):
                albedo = _lobe_integral(kind, math.radians(deg), n)
                results[(kind, n, deg)] = albedo
                assert albedo <= 1.0 + 1e-4, f"{kind} n={n} theta_v={deg}: {albedo}"
    for kind in ("phong", "blinn"):
        for n in (0.0, 1.0, 10.0, 100.0, 1e3):
            assert results[(kind, n, 0.0)] == pytest.approx(1.0, abs=1e-3), (kind, n)
    MEASURED["energy"] = results
