"""The Principled BSDF's float64 twin and its tables: Cycles' stored values, energy
conservation, limits, and finiteness over 10^4 stress configurations."""

import numpy as np
import pytest

from devkit.twin_checks import unit
from lucent.core.scene_data import PrincipledData
from lucent.reference import principled as pr
from lucent.reference import principled_tables as pt
from lucent.reference import sheen as sh


def test_ggx_albedo_table_matches_cycles():
    """Cycles' shader.tables values (quoted in docs/MATERIALS.md) at the cells we know, and
    the cosine-weighted average of our table against Cycles' ggx_Eavg."""
    e = pt.tables()["ggx_E"]
    assert e[31, 31] == pytest.approx(0.306853, abs=5e-4)  # rough 1, mu 1
    assert e[1, 31] == pytest.approx(0.888202, abs=5e-4)  # rough 1, mu 1/31
    np.testing.assert_allclose(
        e[1, :6], [1.0, 0.999451, 0.990086, 0.954714, 0.911203, 0.891678], atol=5e-4
    )
    mu = np.arange(32) / 31
    e_avg = np.trapz(2.0 * mu[:, None] * e, mu, axis=0)
    np.testing.assert_allclose(e_avg, pt.GGX_EAVG, atol=2.5e-3)  # trapezoid on 32 nodes


def _sphere_directions(n, rng):
    return unit(rng.normal(size=(n, 3)))


def _hemisphere_integral(c, V, n=200_000, seed=1):
    """Monte Carlo of the whole BSDF's albedo (diffuse + lobes) at view V, uniform sampling."""
    rng = np.random.default_rng(seed)
    L = _sphere_directions(n, rng)
    L[:, 2] = np.abs(L[:, 2])
    N = np.broadcast_to([0.0, 0.0, 1.0], L.shape)
    diffuse, specular = pr.principled_light(c, N, L, np.broadcast_to(V, L.shape))
    return (diffuse + specular).mean(axis=0) * 2.0 * np.pi


@pytest.mark.parametrize("roughness", [0.3, 0.6, 1.0])
def test_white_metal_conserves_energy(roughness):
    """Multiscatter GGX with F = 1 reflects everything (Cycles' energy compensation)."""
    c = pr.prepare(PrincipledData(base_color=(1, 1, 1), metallic=1.0, roughness=roughness))
    for mu in (0.9, 0.5):
        V = np.array([np.sqrt(1 - mu * mu), 0.0, mu])
        np.testing.assert_allclose(_hemisphere_integral(c, V), 1.0, atol=0.02)


def test_white_dielectric_on_white_diffuse_stays_at_most_one():
    c = pr.prepare(PrincipledData(base_color=(1, 1, 1), roughness=0.5))
    total = _hemisphere_integral(c, np.array([0.6, 0.0, 0.8]))
    assert (total <= 1.02).all() and (total >= 0.9).all()


def test_specular_level_zero_is_lambert_exactly():
    c = pr.prepare(PrincipledData(base_color=(0.5, 0.6, 0.7), specular_ior_level=0.0))
    assert pr.principled_lobes(PrincipledData(specular_ior_level=0.0)) == ()
    rng = np.random.default_rng(3)
    N = np.broadcast_to([0.0, 0.0, 1.0], (500, 3))
    L, V = unit(rng.normal(size=(500, 3))), unit(np.abs(rng.normal(size=(500, 3))))
    diffuse, specular = pr.principled_light(c, N, L, V)
    np.testing.assert_array_equal(specular, 0.0)
    expected = np.array([0.5, 0.6, 0.7]) * np.maximum(L[:, 2], 0.0)[:, None] / np.pi
    np.testing.assert_allclose(diffuse, expected, rtol=1e-12)


def test_fresnel_limits():
    assert pr.fresnel_dielectric(1.0, 1.5) == pytest.approx(0.04)
    assert pr.fresnel_dielectric(0.0, 1.5) == pytest.approx(1.0)
    assert pr.fresnel_dielectric(0.5, 1.0) == pytest.approx(0.0, abs=1e-12)
    assert pr.ior_from_f0(pr.f0_from_ior(1.45)) == pytest.approx(1.45)
    f0 = np.array([0.9, 0.6, 0.2])
    np.testing.assert_allclose(pr.fresnel_f82(np.array([1.0]), f0, np.zeros(3))[0], f0)
    # F82 tint: at 82 degrees (cos = 1/7) the reflectance is tint x Schlick's.
    tint = np.array([0.5, 0.8, 1.0])
    b = pr.f82_tint_b(f0, tint)
    schlick = pr.fresnel_f82(np.array([1 / 7]), f0, np.zeros(3))[0]
    np.testing.assert_allclose(pr.fresnel_f82(np.array([1 / 7]), f0, b)[0], tint * schlick)


def test_stress_is_finite_and_non_negative():
    """10^4 configurations: roughness 0, grazing angles, IOR 1, metallic 1 with black tint,
    sheen at roughness 0, full anisotropy with degenerate tangents."""
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(100):
        p = PrincipledData(
            base_color=tuple(rng.choice([0.0, 0.3, 1.0], size=3)),
            metallic=float(rng.choice([0.0, 0.5, 1.0])),
            roughness=float(rng.choice([0.0, 1e-3, 0.2, 1.0])),
            ior=float(rng.choice([1.0, 1.0001, 1.5, 3.0])),
            specular_ior_level=float(rng.choice([0.0, 0.5, 1.0])),
            specular_tint=tuple(rng.choice([0.0, 1.0], size=3)),
            coat_weight=float(rng.choice([0.0, 1.0])),
            coat_roughness=float(rng.choice([0.0, 0.5])),
            sheen_weight=float(rng.choice([0.0, 1.0, 2.0])),
            sheen_roughness=float(rng.choice([0.0, 1e-3, 0.5, 1.0])),
            anisotropic=float(rng.choice([0.0, 0.5, 1.0])),
            anisotropic_rotation=float(rng.random()),
        )
        c = pr.prepare(p)
        N = np.broadcast_to([0.0, 0.0, 1.0], (100, 3))
        L = unit(rng.normal(size=(100, 3)))
        V = unit(rng.normal(size=(100, 3)) * [1, 1, 0.05] + [0, 0, 1e-3])
        radial = rng.normal(size=(100, 3)) * rng.choice([0.0, 1.0], size=(100, 1))
        frame = pr.principled_tangent(N, N, radial, np.full(100, p.anisotropic_rotation))
        diffuse, specular = pr.principled_light(c, N, L, V, frame=frame)
        for out in (diffuse, specular):
            assert np.isfinite(out).all() and (out >= 0.0).all(), p
        checked += len(L)
    assert checked >= 10_000


@pytest.mark.parametrize("mu", [0.05, 0.5, 1.0])
@pytest.mark.parametrize("roughness", [0.1, 0.3, 1.0])
def test_sheen_lobe_is_normalised_and_its_albedo_bounded(mu, roughness):
    """The LTC integrates to 1 over the hemisphere (its albedo is the fit's), and the fit's
    albedo stays in [0, 1]."""
    rng = np.random.default_rng(5)
    L = _sphere_directions(400_000, rng)
    L[:, 2] = np.abs(L[:, 2])
    N = np.broadcast_to([0.0, 0.0, 1.0], L.shape)
    V = np.broadcast_to([np.sqrt(1.0 - mu * mu), 0.0, mu], L.shape)
    a, b, albedo = sh.sheen_ltc(mu, roughness)
    integral = sh.sheen_lobe(N, *sh.sheen_frame(N, V), L, a, b).mean() * 2.0 * np.pi
    assert integral == pytest.approx(1.0, abs=0.01)
    assert 0.0 <= albedo <= 1.0


def test_white_sheen_over_a_white_base_stays_at_most_one():
    """The sheen takes its albedo from the layers below (Cycles' closure_layering_weight)."""
    c = pr.prepare(PrincipledData(base_color=(1, 1, 1), sheen_weight=1.0, sheen_roughness=1.0))
    for mu in (0.2, 0.7):
        total = _hemisphere_integral(c, np.array([np.sqrt(1 - mu * mu), 0.0, mu]))
        assert (total <= 1.02).all() and (total >= 0.9).all()


def test_anisotropy_zero_is_the_isotropic_lobe_and_rotation_turns_it():
    rng = np.random.default_rng(9)
    N = np.broadcast_to([0.0, 0.0, 1.0], (2000, 3))
    L, V = (
        unit(rng.normal(size=(2000, 3)) + [0, 0, 1]),
        unit(rng.normal(size=(2000, 3)) + [0, 0, 1]),
    )
    X, Y = pr.principled_tangent(N, N, np.broadcast_to([1.0, 0.0, 0.0], N.shape), np.zeros(2000))
    np.testing.assert_allclose(X, np.broadcast_to([1.0, 0.0, 0.0], N.shape), atol=1e-12)
    iso, _ = pr.ggx_single_scatter(N, L, V, 0.2)
    same, _ = pr.ggx_single_scatter_aniso(N, X, Y, L, V, 0.2, 0.2)
    np.testing.assert_allclose(same, iso, rtol=1e-9)
    # A quarter turn swaps the axes: alpha_x along Y is alpha_y along X.
    ax, ay = pr.anisotropic_alphas(0.2, 0.8)
    X4, Y4 = pr.principled_tangent(
        N, N, np.broadcast_to([1.0, 0.0, 0.0], N.shape), np.full(2000, 0.25)
    )
    turned, _ = pr.ggx_single_scatter_aniso(N, X4, Y4, L, V, ax, ay)
    swapped, _ = pr.ggx_single_scatter_aniso(N, X, Y, L, V, ay, ax)
    np.testing.assert_allclose(turned, swapped, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("sigma", [0.5, 1.0])
def test_rough_diffuse_white_conserves_energy(sigma):
    """Cycles' Oren-Nayar with its multiple-scattering term reflects all of a white albedo
    (OpenPBR's energy-preserving form); without the term it would lose up to ~10 %."""
    c = pr.prepare(
        PrincipledData(base_color=(1, 1, 1), specular_ior_level=0.0, diffuse_roughness=sigma)
    )
    for mu in (0.3, 0.9):
        total = _hemisphere_integral(c, np.array([np.sqrt(1 - mu * mu), 0.0, mu]))
        assert total == pytest.approx(np.ones(3), abs=0.02)


def test_oren_nayar_multiscatter_is_cycles_direct_form():
    """The cancelled form equals Cycles' E_ms (1 - E_v)(1 - E_l) where that is well defined."""
    rng = np.random.default_rng(13)
    sigma, nv, nl = rng.uniform(0.01, 1.0, 500), rng.random(500), rng.random(500)
    albedo = rng.random((500, 3))
    a, b = pr.oren_nayar_ab(sigma)
    e_avg = a * np.pi + ((2 * np.pi - 5.6) / 3) * b
    e_ms = (
        albedo**2 * (e_avg / (1 - e_avg))[:, None] / (np.pi * (1 - albedo * (1 - e_avg)[:, None]))
    )
    direct = (
        e_ms
        * (
            (1 - (a * np.pi + b * pr.oren_nayar_g(nv)))
            * (1 - (a * np.pi + b * pr.oren_nayar_g(nl)))
        )[:, None]
    )
    ours = (
        pr.oren_nayar_multiscatter(albedo, sigma, nv)
        * (b * (np.pi / 2 - 2 / 3 - pr.oren_nayar_g(nl)))[:, None]
    )
    np.testing.assert_allclose(ours, direct, rtol=1e-9, atol=1e-15)
