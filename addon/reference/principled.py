"""Float64 twin of shaders/lighting/principled.glsl: Cycles' Principled BSDF (v2, Blender 4.2+)
for light from one direction, as Cycles evaluates it (intern/cycles/kernel/closure/
bsdf_microfacet.h, bsdf_util.h, svm/closure.h; docs/MATERIALS.md lists the formulas).

Conventions: V towards the viewer, L towards the light, N the shading normal, all unit; the
functions return f * cos(N, L). Arrays broadcast over a leading axis.
"""

import numpy as np

from .guards import PI, load_defines, safe_normalize
from .lights import orthonormal_frame
from .sheen import sheen_frame, sheen_lobe, sheen_ltc

# Cycles' BSDF_ROUGHNESS_SQ_THRESH: a lobe with alpha_x * alpha_y at or below it is a mirror,
# which a light from one direction never hits (no highlight below roughness ~0.0038).
_DEFINES = load_defines("principled.glsl", prefix="LUCENT_")  # the guards, defined there
SINGULAR_ALPHA_SQ = _DEFINES["LUCENT_SINGULAR_ALPHA_SQ"]
# Cycles clamps F0 to this when it turns Specular IOR Level into an IOR (principled.glsl).
MAX_F0 = _DEFINES["LUCENT_MAX_F0"]


def _dot(a, b):
    return np.sum(a * b, axis=-1)


def f0_from_ior(ior):
    return ((ior - 1.0) / (ior + 1.0)) ** 2


def ior_from_f0(f0):
    c = np.sqrt(np.clip(f0, 0.0, MAX_F0))
    return (1.0 + c) / (1.0 - c)


def fresnel_dielectric(cos_i, eta):
    """Unpolarised Fresnel reflectance of a dielectric of relative IOR eta (1 under total
    internal reflection)."""
    cos_i = np.abs(np.asarray(cos_i, np.float64))
    eta_cos_t_sq = eta * eta - (1.0 - cos_i * cos_i)
    tir = eta_cos_t_sq <= 0.0
    cos_t = -np.sqrt(np.maximum(eta_cos_t_sq, 0.0)) / eta
    r_s = (cos_i + eta * cos_t) / (cos_i - eta * cos_t)
    r_p = (cos_t + eta * cos_i) / (eta * cos_i - cos_t)
    return np.where(tir, 1.0, 0.5 * (r_s * r_s + r_p * r_p))


def fresnel_dielectric_fss(eta):
    """The hemispherical average of fresnel_dielectric (Kulla-Conty fit Cycles uses)."""
    eta = np.asarray(eta, np.float64)
    below = 0.997118 + eta * (0.1014 - eta * (0.965241 + eta * 0.130607))
    return np.where(eta < 1.0, below, (eta - 1.0) / (4.08567 + 1.00071 * eta))


def f82_tint_b(f0, tint):
    """F82-tint's B: the metal's reflectance at 82 degrees is `tint` times Schlick's."""
    f = 6.0 / 7.0
    f5 = f**5
    schlick = f0 + (1.0 - f0) * f5
    return schlick * (7.0 / (f5 * f)) * (1.0 - tint)


def fresnel_f82(cos_i, f0, b):
    s = np.clip(1.0 - cos_i, 0.0, 1.0)[..., None]
    s5 = s**5
    return np.clip(f0 + (1.0 - f0) * s5 - b * cos_i[..., None] * s5 * s, 0.0, 1.0)


def f82_fss(f0, b):
    return f0 + (1.0 - f0) / 21.0 - b / 126.0


def ggx_d(sin2_nh, alpha2):
    """GGX's distribution from sin^2 of the half-vector angle (|N x H|^2, which stays accurate
    near the peak where 1 - (N.H)^2 cancels)."""
    s2 = np.minimum(sin2_nh, 1.0)
    return alpha2 / (PI * (s2 + alpha2 * (1.0 - s2)) ** 2)


def ggx_lambda(cos_n, alpha2):
    c2 = np.maximum(cos_n * cos_n, 1e-300)
    return 0.5 * (np.sqrt(1.0 + alpha2 * np.maximum(1.0 / c2 - 1.0, 0.0)) - 1.0)


def ggx_single_scatter(N, L, V, alpha):
    """D * G2 / (4 cos(N,V)) (height-correlated Smith), the reflection lobe with F = 1, times
    cos(N, L); 0 below either horizon or for a singular (mirror) lobe. Also returns H.V."""
    N, L, V = (np.asarray(a, np.float64) for a in (N, L, V))
    alpha = np.asarray(alpha, np.float64)
    alpha2 = alpha * alpha
    cos_nv, cos_nl = _dot(N, V), _dot(N, L)
    H = safe_normalize(V + L)
    cos_hv = _dot(H, V)
    nxh = np.cross(N, H)
    ok = (cos_nv > 0.0) & (cos_nl >= 0.0) & (alpha2 > SINGULAR_ALPHA_SQ)
    d = ggx_d(_dot(nxh, nxh), alpha2)
    lv, ll = ggx_lambda(cos_nv, alpha2), ggx_lambda(cos_nl, alpha2)
    value = d / np.maximum(cos_nv, 1e-300) * 0.25 / (1.0 + lv + ll)
    return np.where(ok, value, 0.0), cos_hv


# Cycles' Principled stretches GGX along the tangent (svm/closure.h): aspect =
# sqrt(1 - 0.9 anisotropic), alpha_x = alpha / aspect, alpha_y = alpha * aspect, so
# alpha_x alpha_y = alpha^2 and the energy tables are read at the same roughness.
ANISOTROPIC_ASPECT_SCALE = _DEFINES["LUCENT_ANISOTROPIC_ASPECT_SCALE"]


def anisotropic_alphas(alpha, anisotropic):
    aspect = np.sqrt(1.0 - np.clip(anisotropic, 0.0, 1.0) * ANISOTROPIC_ASPECT_SCALE)
    return alpha / aspect, alpha * aspect


def rotate_around_axis(p, axis, angle):
    """Rodrigues' rotation of p about the unit axis (Cycles' rotate_around_axis)."""
    p, axis = np.asarray(p, np.float64), np.asarray(axis, np.float64)
    c, s = np.cos(angle)[..., None], np.sin(angle)[..., None]
    return p * c + np.cross(axis, p) * s + axis * _dot(axis, p)[..., None] * (1.0 - c)


# Length of N x T below which the tangent is degenerate (Cycles would normalise a zero
# vector): any frame about N instead.
TANGENT_MIN_LEN = _DEFINES["LUCENT_TANGENT_MIN_LEN"]


def principled_tangent(smooth_N, N, radial, rotation):
    """The anisotropic lobes' frame (X, Y): Cycles' default Tangent (the Geometry node's,
    primitive_tangent: the radial direction about the object's Z axis from the Generated
    coordinate, `radial` = normal_matrix (-(g.y - 0.5), g.x - 0.5, 0), made perpendicular to
    the smooth normal), rotated about N by 2 pi rotation, then make_orthonormals_tangent(N, T).
    Where the radial direction vanishes (the Z axis) or lies along N, any frame about N."""
    smooth_N, N = np.asarray(smooth_N, np.float64), np.asarray(N, np.float64)
    T = np.cross(smooth_N, safe_normalize(np.cross(radial, smooth_N)))
    T = rotate_around_axis(T, N, 2.0 * PI * np.asarray(rotation, np.float64))
    Y = np.cross(N, T)
    length = np.linalg.norm(Y, axis=-1, keepdims=True)
    fallback = orthonormal_frame(N)[0]
    Y = np.where(length > TANGENT_MIN_LEN, Y / np.maximum(length, 1e-300), fallback)
    return np.cross(Y, N), Y


def ggx_single_scatter_aniso(N, X, Y, L, V, alpha_x, alpha_y):
    """ggx_single_scatter for the anisotropic GGX of Cycles (bsdf_aniso_D,
    bsdf_aniso_lambda) in the frame (X, Y, N)."""
    N, X, Y, L, V = (np.asarray(a, np.float64) for a in (N, X, Y, L, V))
    ax, ay = np.asarray(alpha_x, np.float64), np.asarray(alpha_y, np.float64)
    H = safe_normalize(V + L)
    cos_hv = _dot(H, V)
    cos_nv, cos_nl = _dot(N, V), _dot(N, L)
    ok = (cos_nv > 0.0) & (cos_nl >= 0.0) & (ax * ay > SINGULAR_ALPHA_SQ)
    ax, ay = np.where(ok, ax, 1.0), np.where(ok, ay, 1.0)  # a mirror: no lobe to evaluate
    hx, hy, hz = _dot(X, H) / ax, _dot(Y, H) / ay, _dot(N, H)
    d = 1.0 / (PI * ax * ay * (hx * hx + hy * hy + hz * hz) ** 2)

    def lam(w, cos_n):
        c2 = np.maximum(cos_n * cos_n, 1e-300)
        t = ((ax * _dot(X, w)) ** 2 + (ay * _dot(Y, w)) ** 2) / c2
        return 0.5 * (np.sqrt(1.0 + t) - 1.0)

    value = d / np.maximum(cos_nv, 1e-300) * 0.25 / (1.0 + lam(V, cos_nv) + lam(L, cos_nl))
    return np.where(ok, value, 0.0), cos_hv


def ensure_valid_specular_reflection(Ng, wi, N):
    """Twin of ensure_valid_specular_reflection (Cycles' bsdf_util.h; wi: the GLSL's I,
    towards the viewer): N raised towards Ng until the mirror direction of wi leaves at min(0.9 wi.Ng, 0.01) above the surface."""
    Ng, wi, N = (np.asarray(a, np.float64) for a in (Ng, wi, N))
    R = 2.0 * _dot(N, wi)[..., None] * N - wi
    Iz = _dot(wi, Ng)
    threshold = np.minimum(0.9 * Iz, 0.01)
    X = N - _dot(N, Ng)[..., None] * Ng
    len_sq = _dot(X, X)
    X = np.where((len_sq > 1e-20)[..., None], X / np.sqrt(np.maximum(len_sq, 1e-300))[..., None], N)
    Ix = _dot(wi, X)
    a = Ix * Ix + Iz * Iz
    b = 2.0 * (a + Iz * threshold)
    c = (threshold + Iz) ** 2
    root = np.sqrt(np.maximum(b * b - 4.0 * a * c, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):  # the GLSL's stable form of the root
        Nz2 = np.where(Ix < 0.0, 0.25 * (b + root) / a, c / (b + root))
    raised = (
        np.sqrt(np.maximum(1.0 - Nz2, 0.0))[..., None] * X
        + np.sqrt(np.maximum(Nz2, 0.0))[..., None] * Ng
    )
    return np.where((_dot(Ng, R) >= threshold)[..., None], N, raised)


def multiscatter(fss, e, e_avg):
    """(lobe multiplier, closure weight multiplier) of Cycles' energy compensation for a lobe
    of single-scattering albedo e, average e_avg and average Fresnel fss."""
    e = np.maximum(e, 1e-7)
    fms = fss * e_avg / (1.0 - fss * (1.0 - e_avg))
    lobe = 1.0 + fms * (1.0 - e) / e
    return lobe, lobe * e


# Cycles' Principled diffuse with Diffuse Roughness (Blender 4.3+, bsdf_oren_nayar.h):
# Fujii's improved Oren-Nayar plus OpenPBR's energy-preserving multiple-scattering term.
# Below this roughness Cycles makes a Lambert closure instead.
ROUGH_DIFFUSE_MIN = 1e-5


def oren_nayar_g(cos_theta):
    """Cycles' bsdf_oren_nayar_G: the directional albedo's roughness part (a Taylor form
    below cos 1e-6, where tan(theta) misbehaves)."""
    c = np.asarray(cos_theta, np.float64)
    safe = np.maximum(c, 1e-6)
    s = np.sqrt(np.maximum(1.0 - safe * safe, 0.0))
    theta = np.arccos(np.clip(safe, -1.0, 1.0))
    g = s * (theta - 2.0 / 3.0 - s * safe) + 2.0 / 3.0 * (s / safe) * (1.0 - s * s * s)
    return np.where(c < 1e-6, (PI / 2.0 - 2.0 / 3.0) - c, g)


def oren_nayar_ab(sigma):
    a = 1.0 / (PI + np.clip(sigma, 0.0, 1.0) * (PI / 2.0 - 2.0 / 3.0))
    return a, np.clip(sigma, 0.0, 1.0) * a


# 1 - E = sigma (c0 - G) / (pi + c0 sigma) for the albedo E = a pi + b G (c0 = pi/2 - 2/3),
# and E_avg = a pi + c1 b (c1 = (2 pi - 5.6) / 3): written so, the multiple-scattering term
# has sigma cancelled instead of E_avg / (1 - E_avg) dividing by a float32 zero as
# sigma -> 0 (Cycles' direct form gives inf * 0 there). Same value in exact arithmetic.
_ON_C0 = PI / 2.0 - 2.0 / 3.0
FLT_MIN = _DEFINES["LUCENT_FLT_MIN"]  # under t / max(N.L, N.V), as Cycles (principled.glsl)
_ON_C1 = (2.0 * PI - 5.6) / 3.0


def oren_nayar_multiscatter(albedo, sigma, cos_nv):
    """The view's part of the multiple-scattering term, Cycles' multiscatter_term
    E_ms (1 - E_v) (bsdf_oren_nayar_setup) in the cancelled form, RGB."""
    albedo = np.clip(albedo, 0.0, 1.0)
    sigma = np.asarray(np.clip(sigma, 0.0, 1.0), np.float64)
    one_minus_avg = (_ON_C0 - _ON_C1) * sigma / (PI + _ON_C0 * sigma)
    ratio = (PI + _ON_C1 * sigma) / ((_ON_C0 - _ON_C1) * (PI + _ON_C0 * sigma))
    loss_v = _ON_C0 - oren_nayar_g(np.maximum(cos_nv, 0.0))
    e_ms = albedo * albedo / (PI * (1.0 - albedo * one_minus_avg[..., None]))
    return e_ms * (ratio * loss_v)[..., None]


def oren_nayar_cos(N, L, V, sigma, multiscatter):
    """f * cos per unit albedo (RGB: the multiple scattering depends on the colour)."""
    a, b = oren_nayar_ab(sigma)
    nl = np.maximum(_dot(N, L), 0.0)
    nv = np.maximum(_dot(N, V), 0.0)
    t = _dot(L, V) - nl * nv
    t = np.where(t > 0.0, t / (np.maximum(nl, nv) + FLT_MIN), t)
    loss_l = b * (_ON_C0 - oren_nayar_g(nl))  # sigma (c0 - G) / (pi + c0 sigma)
    return nl[..., None] * ((a + b * t)[..., None] + multiscatter * loss_l[..., None])


# -- one material ------------------------------------------------------------------------------

WEIGHT_CUTOFF = 1e-5  # Cycles' CLOSURE_WEIGHT_CUTOFF: lighter closures are not made at all


def principled_lobes(p) -> tuple:
    """Which lobes a material has (lighter ones are not made, as in Cycles): the variant
    compiles only these."""
    lobes = []
    if p.glossy is not None:
        lobes.append("GLOSSY")  # a Glossy BSDF: that lobe alone
    if max(float(p.sheen_weight), 0.0) > WEIGHT_CUTOFF:
        lobes.append("SHEEN")
    if max(float(p.coat_weight), 0.0) > WEIGHT_CUTOFF:
        lobes.append("COAT")
    if float(np.clip(p.metallic, 0.0, 1.0)) > WEIGHT_CUTOFF:
        lobes.append("METAL")
    level = max(float(p.specular_ior_level), 0.0)
    if max(float(p.ior), 1e-5) != 1.0 and level > 0.0:
        lobes.append("SPECULAR")
    if float(np.clip(p.diffuse_roughness, 0.0, 1.0)) >= ROUGH_DIFFUSE_MIN:
        lobes.append("ROUGH_DIFFUSE")  # Oren-Nayar for the Lambert part
    if float(np.clip(p.anisotropic, 0.0, 1.0)) > 0.0:
        lobes.append("ANISOTROPIC")  # not a lobe: the metal and specular lobes stretched
    return tuple(sorted(lobes))


def dielectric(ior, specular_ior_level, tint):
    """The dielectric lobe's (eta, F0(eta), tinted F0, Fss) from IOR, Specular IOR Level and
    Specular Tint (clamped as Cycles' svm_node_closure_bsdf): a level other than 0.5 scales
    F0 by 2 level and re-derives eta (F0 <= MAX_F0). Per material here, per pixel on the GPU
    where a graph sets one of them (principled.glsl principled_dielectric)."""
    ior = max(float(ior), 1e-5)
    level = max(float(specular_ior_level), 0.0)
    eta, f0 = ior, float(f0_from_ior(ior))
    if level != 0.5:
        f0 *= 2.0 * level
        eta = float(ior_from_f0(f0))
        if ior < 1.0:
            eta = 1.0 / eta
    f0_eta = float(f0_from_ior(eta))
    f0t = np.clip(f0 * np.asarray(tint, np.float64), 0.0, 1.0)
    s_fss = np.clip((float(fresnel_dielectric_fss(eta)) - f0_eta) / (1.0 - f0_eta), 0.0, 1.0)
    return eta, f0_eta, f0t, f0t + (1.0 - f0t) * s_fss


def prepare(p) -> dict:
    """Per-material constants from Principled inputs `p` (a PrincipledData): what the GPU
    gets in the MaterialBlock. The lookup rows hold E (32 view-cosine nodes) and the
    albedo estimate's s (16 nodes) at this material's roughnesses and IORs."""
    from . import principled_tables as pt

    base = np.maximum(np.asarray(p.base_color[:3], np.float64), 0.0)
    clamped = np.minimum(base, 1.0)
    rough = float(np.clip(p.roughness, 0.0, 1.0))
    tint = np.maximum(np.asarray(p.specular_tint[:3], np.float64), 0.0)
    eta, f0_eta, f0t, spec_fss = dielectric(p.ior, p.specular_ior_level, tint)
    metal_f0 = clamped
    metal_tint = np.minimum(tint, 1.0)
    metal_b = np.where(metal_tint == 1.0, 0.0, f82_tint_b(metal_f0, metal_tint))
    coat_rough = float(np.clip(p.coat_roughness, 0.0, 1.0))
    coat_ior = max(float(p.coat_ior), 1.0)
    return {
        "base": base,
        "metallic": float(np.clip(p.metallic, 0.0, 1.0)),
        "alpha": min(rough * rough, 1.0),
        "eta": eta,
        "f0_eta": f0_eta,
        "f0t": f0t,
        "spec_fss": spec_fss,
        "metal_f0": metal_f0,
        "metal_b": metal_b,
        "metal_fss": f82_fss(metal_f0, metal_b),
        "e_avg": pt.ggx_eavg(rough),
        "e_row": pt.ggx_e_row(rough),
        "s_row": pt.schlick_ior_s_row(rough, f0_eta),
        "coat_weight": max(float(p.coat_weight), 0.0),
        "coat_alpha": coat_rough * coat_rough,
        "coat_ior": coat_ior,
        "coat_f0": float(f0_from_ior(coat_ior)),
        "coat_fss": float(fresnel_dielectric_fss(coat_ior)),
        "coat_tint": np.maximum(np.asarray(p.coat_tint[:3], np.float64), 0.0),
        "coat_e_avg": pt.ggx_eavg(coat_rough),
        "coat_e_row": pt.ggx_e_row(coat_rough),
        "coat_s_row": pt.schlick_ior_s_row(coat_rough, f0_from_ior(coat_ior)),
        "transmission": float(np.clip(p.transmission, 0.0, 1.0)),
        "emission": np.asarray(p.emission[:3], np.float64),
        "sheen_weight": max(float(p.sheen_weight), 0.0),
        "sheen": max(float(p.sheen_weight), 0.0)
        * np.maximum(np.asarray(p.sheen_tint[:3], np.float64), 0.0),
        "sheen_roughness": float(np.clip(p.sheen_roughness, 0.0, 1.0)),
        "anisotropic": float(np.clip(p.anisotropic, 0.0, 1.0)),
        "anisotropic_rotation": float(p.anisotropic_rotation),
        "diffuse_roughness": float(np.clip(p.diffuse_roughness, 0.0, 1.0)),
        "roughness": rough,
        "glossy": p.glossy,
    }


def layers(c, N, V, rough=None, metallic=None, transmission=None) -> dict:
    """The view-dependent part: each lobe's closure weight (RGB) and energy-compensation
    multiplier at this view, as Cycles' closure setup computes them (svm/closure.h).
    `rough`, `metallic`: per-point values where the material's graphs give them (the full
    tables are read at each roughness, as on the GPU); None: the material's constants."""
    from .principled_tables import ggx_e_at, ggx_eavg_at, lookup_mu, s_ior_at

    N, V = np.asarray(N, np.float64), np.asarray(V, np.float64)
    mu = np.clip(_dot(N, V), 0.0, 1.0)
    metallic_value = c["metallic"] if metallic is None else np.clip(metallic, 0.0, 1.0)[..., None]
    w = np.ones(mu.shape + (3,))
    out = {}
    if c["sheen_weight"] > WEIGHT_CUTOFF:
        # The first layer (Cycles: its normal mixes towards the coat's by the coat weight;
        # the coat's normal is N here).
        a, b, albedo = sheen_ltc(_dot(N, V), c["sheen_roughness"])
        tinted = c["sheen"] * albedo[..., None]
        out["sheen"] = tinted * w
        out["sheen_ltc"] = (*sheen_frame(N, V), a, b)
        w = w * np.clip(1.0 - np.max(tinted, axis=-1), 0.0, 1.0)[..., None]
    if c["coat_weight"] > WEIGHT_CUTOFF:
        e = lookup_mu(c["coat_e_row"], mu)
        mult, dark = multiscatter(c["coat_fss"], e, c["coat_e_avg"])
        out["coat"] = c["coat_weight"] * w * mult[..., None]
        s = lookup_mu(c["coat_s_row"], mu)
        albedo = c["coat_weight"] * dark * (c["coat_f0"] + (1.0 - c["coat_f0"]) * s)
        w = w * np.clip(1.0 - albedo, 0.0, 1.0)[..., None]
        cos_nt = np.sqrt(np.maximum(1.0 - (1.0 - mu * mu) / c["coat_ior"] ** 2, 1e-12))
        tinted = c["coat_tint"] ** (1.0 / cos_nt[..., None])
        w = w * (1.0 + (tinted - 1.0) * c["coat_weight"])
    out["emission"] = c["emission"] * w
    if rough is None:
        e = lookup_mu(c["e_row"], mu)[..., None]
        e_avg = c["e_avg"]
        s_spec = lookup_mu(c["s_row"], mu)[..., None]
    else:
        r = np.clip(rough, 0.0, 1.0)
        e = ggx_e_at(r, mu)[..., None]
        e_avg = ggx_eavg_at(r)[..., None]
        s_spec = s_ior_at(r, mu, c["f0_eta"] ** 0.25)[..., None]
    if c["glossy"] is not None:
        # A Glossy BSDF (svm/closure.h, CLOSURE_BSDF_MICROFACET_(MULTI_)GGX_ID): the colour is
        # the closure weight, the Fresnel constant; Multiscatter GGX compensates the energy
        # with Fss = the colour (bsdf_microfacet_setup_fresnel_constant). Nothing below it.
        mult = multiscatter(c["base"], e, e_avg)[0] if c["glossy"] == "MULTI_GGX" else 1.0
        out["glossy"] = c["base"] * w * mult
        w = np.zeros_like(w)
    if metallic is not None or c["metallic"] > WEIGHT_CUTOFF:
        mult, _dark = multiscatter(c["metal_fss"], e, e_avg)
        out["metal"] = metallic_value * w * mult
        w = w * (1.0 - metallic_value)
    # Transmission: Cycles' glass closure of this weight reflects with the dielectric's
    # Fresnel (generalized Schlick from F0 x tint, the real curve's shape), so its reflection
    # is the specular lobe's, taken here with the dielectric's energy compensation
    # (approximation: Cycles uses its glass tables); its refraction lights nothing below.
    transmission = c["transmission"] if transmission is None else np.clip(transmission, 0, 1)
    covered = w  # the dielectric and the glass together
    w = (
        w * (1.0 - np.asarray(transmission, np.float64))[..., None]
        if np.ndim(transmission)
        else w * (1.0 - transmission)
    )
    if c["eta"] != 1.0:
        mult, dark = multiscatter(c["spec_fss"], e, e_avg)
        out["specular"] = covered * mult
        albedo = np.max(dark * (c["f0t"] + (1.0 - c["f0t"]) * s_spec), axis=-1)
        w = w * np.clip(1.0 - albedo, 0.0, 1.0)[..., None]
    out["diffuse"] = c["base"] * w
    return out


def principled_light(c, N, L, V, rough=None, metallic=None, frame=None):
    """(diffuse, specular), RGB f * cos per unit irradiance from direction L: the Lambert part
    and the sum of the sheen, coat, metal and dielectric specular lobes. `frame`: the (X, Y)
    tangent frame of an anisotropic material (principled_tangent)."""
    N, L, V = (np.asarray(a, np.float64) for a in (N, L, V))
    lw = layers(c, N, V, rough, metallic)
    if c["diffuse_roughness"] >= ROUGH_DIFFUSE_MIN:
        sigma = c["diffuse_roughness"]
        ms = oren_nayar_multiscatter(c["base"], sigma, _dot(N, V))
        diffuse = lw["diffuse"] * oren_nayar_cos(N, L, V, sigma, ms)
    else:
        diffuse = lw["diffuse"] * (np.maximum(_dot(N, L), 0.0) / PI)[..., None]
    specular = np.zeros_like(diffuse)
    if "sheen" in lw:
        T, B, a, b = lw["sheen_ltc"]
        specular += lw["sheen"] * sheen_lobe(N, T, B, L, a, b)[..., None]
    if "coat" in lw:
        ss, cos_hv = ggx_single_scatter(N, L, V, c["coat_alpha"])
        specular += lw["coat"] * (ss * fresnel_dielectric(cos_hv, c["coat_ior"]))[..., None]
    alpha = c["alpha"] if rough is None else np.minimum(np.clip(rough, 0.0, 1.0) ** 2, 1.0)
    if c["anisotropic"] > 0.0:
        alpha_x, alpha_y = anisotropic_alphas(alpha, c["anisotropic"])
        ss, cos_hv = ggx_single_scatter_aniso(N, *frame, L, V, alpha_x, alpha_y)
    else:
        ss, cos_hv = ggx_single_scatter(N, L, V, alpha)
    if "glossy" in lw:
        specular += lw["glossy"] * ss[..., None]
    if "metal" in lw:
        specular += lw["metal"] * ss[..., None] * fresnel_f82(cos_hv, c["metal_f0"], c["metal_b"])
    if "specular" in lw:
        f_real = fresnel_dielectric(cos_hv, c["eta"])
        s = np.clip((f_real - c["f0_eta"]) / (1.0 - c["f0_eta"]), 0.0, 1.0)[..., None]
        specular += lw["specular"] * ss[..., None] * (c["f0t"] + (1.0 - c["f0t"]) * s)
    return diffuse, specular
