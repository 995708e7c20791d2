"""Float64 twin of shaders/surface/nodes.glsl: Blender's colour nodes as Cycles evaluates them."""

import numpy as np

from ..core.material_ir import BLENDS, LUMA_COEFFICIENTS, MATH_OPS, VECTOR_MATH_OPS


def _mix(a, b, t):
    return a + (b - a) * t


def node_mix_blend(blend, t, a, b) -> np.ndarray:
    t = np.asarray(t, np.float64)[..., None]
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    name = BLENDS[blend] if isinstance(blend, int) else blend
    if name == "MULTIPLY":
        return _mix(a, a * b, t)
    if name == "ADD":
        return a + t * b
    if name == "SUBTRACT":
        return a - t * b
    if name == "SCREEN":
        return 1.0 - ((1.0 - t) + t * (1.0 - b)) * (1.0 - a)
    if name == "DARKEN":
        return _mix(a, np.minimum(a, b), t)
    if name == "LIGHTEN":
        return _mix(a, np.maximum(a, b), t)
    if name == "DIFFERENCE":
        return _mix(a, np.abs(a - b), t)
    return _mix(a, b, t)


def rgb_to_gray(color) -> np.ndarray:
    """Twin of rgb_to_gray: a colour read by a float socket (Cycles' linear_rgb_to_gray)."""
    return np.asarray(color, dtype=np.float64) @ np.asarray(LUMA_COEFFICIENTS)


def node_invert(t, color) -> np.ndarray:
    color = np.asarray(color, np.float64)
    return _mix(color, 1.0 - color, np.asarray(t, np.float64)[..., None])


def node_gamma(color, gamma) -> np.ndarray:
    color = np.asarray(color, np.float64)
    gamma = np.asarray(gamma, np.float64)[..., None]
    with np.errstate(invalid="ignore"):
        return np.where(color > 0.0, np.power(np.maximum(color, 1e-300), gamma), color)


def node_math(op, a, b) -> np.ndarray:
    """Twin of node_math: the Math node as Cycles evaluates it (safe divide and power)."""
    name = MATH_OPS[op] if isinstance(op, int) else op
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if name == "ADD":
        return a + b
    if name == "SUBTRACT":
        return a - b
    if name == "MULTIPLY":
        return a * b
    if name == "DIVIDE":
        return np.where(b != 0.0, a / np.where(b != 0.0, b, 1.0), 0.0)
    if name == "POWER":
        with np.errstate(invalid="ignore", divide="ignore"):
            positive = np.power(np.abs(a), b)
            sign = np.where(np.mod(b, 2.0) == 0.0, 1.0, -1.0)
            out = np.where(a < 0.0, positive * sign, positive)
            return np.where((a < 0.0) & (b != np.floor(b)), 0.0, out)
    if name == "MINIMUM":
        return np.minimum(a, b)
    if name == "MAXIMUM":
        return np.maximum(a, b)
    safe_b = np.where(b != 0.0, b, 1.0)
    unary = {
        "ABSOLUTE": lambda: np.abs(a),
        "SQRT": lambda: np.sqrt(np.maximum(a, 0.0)),
        "FLOOR": lambda: np.floor(a),
        "CEIL": lambda: np.ceil(a),
        "FRACT": lambda: a - np.floor(a),
        "MODULO": lambda: np.where(b != 0.0, np.fmod(a, safe_b), 0.0),
        "FLOORED_MODULO": lambda: np.where(b != 0.0, a - np.floor(a / safe_b) * safe_b, 0.0),
        "LESS_THAN": lambda: (a < b).astype(np.float64),
        "GREATER_THAN": lambda: (a > b).astype(np.float64),
        "SINE": lambda: np.sin(a),
        "COSINE": lambda: np.cos(a),
        "ROUND": lambda: np.floor(a + 0.5),
        "SIGN": lambda: np.sign(a),
    }
    return unary[name]()


def node_bright_contrast(color, bright, contrast) -> np.ndarray:
    color = np.asarray(color, np.float64)
    a = 1.0 + np.asarray(contrast, np.float64)[..., None]
    b = (
        np.asarray(bright, np.float64)[..., None]
        - np.asarray(contrast, np.float64)[..., None] * 0.5
    )
    return np.maximum(a * color + b, 0.0)


def node_clamp(value, low, high, range_mode=False) -> np.ndarray:
    value, low, high = (np.asarray(a, np.float64) for a in (value, low, high))
    swap = range_mode & (low > high)
    return np.clip(value, np.where(swap, high, low), np.where(swap, low, high))


def node_map_range(value, from_min, from_max, to_min, to_max, clamp_result=True) -> np.ndarray:
    value, from_min, from_max, to_min, to_max = (
        np.asarray(a, np.float64) for a in (value, from_min, from_max, to_min, to_max)
    )
    span = np.where(from_max != from_min, from_max - from_min, 1.0)
    factor = np.where(from_max != from_min, (value - from_min) / span, 0.0)
    result = to_min + factor * (to_max - to_min)
    if clamp_result:
        lo, hi = np.minimum(to_min, to_max), np.maximum(to_min, to_max)
        result = np.clip(result, lo, hi)
    return result


def ramp_lookup(table, f, constant=False) -> np.ndarray:
    """Cycles' rgb_ramp_lookup over a ramp's 256-entry table (no extrapolation)."""
    table = np.asarray(table, np.float64)
    f = np.clip(np.asarray(f, np.float64), 0.0, 1.0) * (len(table) - 1)
    i = np.clip(np.floor(f).astype(int), 0, len(table) - 1)
    t = (f - i)[..., None]
    j = np.minimum(i + 1, len(table) - 1)
    mixed = table[i] * (1.0 - t) + table[j] * t
    return table[i] if constant else np.where(t > 0.0, mixed, table[i])


def fresnel_dielectric_cos(cosi, eta) -> np.ndarray:
    c = np.abs(np.asarray(cosi, np.float64))
    eta = np.asarray(eta, np.float64)
    g2 = eta * eta - 1.0 + c * c
    g = np.sqrt(np.maximum(g2, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        A = (g - c) / (g + c)
        B = (c * (g + c) - 1.0) / (c * (g - c) + 1.0)
        value = 0.5 * A * A * (1.0 + B * B)
    return np.where(g2 > 0.0, value, 1.0)


def node_fresnel(ior, N, V, backfacing) -> np.ndarray:
    eta = np.maximum(np.asarray(ior, np.float64), 1e-5)
    eta = np.where(backfacing, 1.0 / eta, eta)
    return fresnel_dielectric_cos(np.sum(np.asarray(V) * np.asarray(N), axis=-1), eta)


def node_layer_weight(blend, N, V, backfacing, facing) -> np.ndarray:
    blend = np.asarray(blend, np.float64)
    cos_nv = np.sum(np.asarray(V, np.float64) * np.asarray(N, np.float64), axis=-1)
    if not facing:
        eta = np.maximum(1.0 - blend, 1e-5)
        eta = np.where(backfacing, eta, 1.0 / eta)
        return fresnel_dielectric_cos(cos_nv, eta)
    cosi = np.abs(cos_nv)
    b = np.clip(blend, 0.0, 1.0 - 1e-5)
    exponent = np.where(b < 0.5, 2.0 * b, 0.5 / (1.0 - b))
    return 1.0 - np.where(blend != 0.5, np.power(cosi, exponent), cosi)


def node_rgb_to_hsv(rgb) -> np.ndarray:
    """Twin of node_rgb_to_hsv (Cycles' rgb_to_hsv)."""
    rgb = np.asarray(rgb, np.float64)
    cmax, cmin = rgb.max(axis=-1), rgb.min(axis=-1)
    delta = cmax - cmin
    s = np.where(cmax != 0.0, delta / np.where(cmax != 0.0, cmax, 1.0), 0.0)
    c = (cmax[..., None] - rgb) / np.where(s != 0.0, delta, 1.0)[..., None]
    r_max, g_max = rgb[..., 0] == cmax, rgb[..., 1] == cmax
    h = np.where(
        r_max,
        c[..., 2] - c[..., 1],
        np.where(g_max, 2.0 + c[..., 0] - c[..., 2], 4.0 + c[..., 1] - c[..., 0]),
    )
    h = h / 6.0
    h = np.where(h < 0.0, h + 1.0, h)
    return np.stack([np.where(s != 0.0, h, 0.0), s, cmax], axis=-1)


def node_hsv_to_rgb(hsv) -> np.ndarray:
    """Twin of node_hsv_to_rgb (Cycles' hsv_to_rgb)."""
    hsv = np.asarray(hsv, np.float64)
    h, s, v = hsv[..., 0], hsv[..., 1], hsv[..., 2]
    h = np.where(h == 1.0, 0.0, h) * 6.0
    i = np.floor(h)
    f = h - i
    p, q, t = v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f))
    sectors = [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v)]
    rgb = np.stack([v, p, q], axis=-1)
    for k, sector in enumerate(sectors):
        rgb = np.where((i == k)[..., None], np.stack(sector, axis=-1), rgb)
    return np.where((s == 0.0)[..., None], v[..., None], rgb)


def node_hue_sat_val(color, hue, saturation, value, factor) -> np.ndarray:
    """Twin of node_hue_sat_val (Cycles' svm_node_hsv)."""
    color = np.asarray(color, np.float64)
    hsv = node_rgb_to_hsv(color)
    turned = hsv[..., 0] + np.asarray(hue, np.float64) + 0.5
    hsv[..., 0] = turned - np.trunc(turned)
    hsv[..., 1] = np.clip(hsv[..., 1] * saturation, 0.0, 1.0)
    hsv[..., 2] = hsv[..., 2] * value
    t = np.asarray(factor, np.float64)[..., None]
    return np.maximum(t * node_hsv_to_rgb(hsv) + (1.0 - t) * color, 0.0)


def _curve_read(column, min_x, max_x, extrapolate, value) -> np.ndarray:
    """Twin of material_codegen's _curve_read on one table column (256 values)."""
    column = np.asarray(column, np.float64)
    last = len(column) - 1
    f = (np.asarray(value, np.float64) - min_x) / ((max_x - min_x) or 1.0)
    inside = ramp_lookup(column[:, None], f)[..., 0]
    if not extrapolate:
        return inside
    low = column[0] + (column[0] - column[1]) * -f * last
    high = column[last] + (column[last] - column[last - 1]) * (f - 1.0) * last
    return np.where(f < 0.0, low, np.where(f > 1.0, high, inside))


def node_rgb_curves(table, min_x, max_x, extrapolate, color, factor) -> np.ndarray:
    """Twin of the generated RGB Curves code (Cycles' svm_node_curves over its table)."""
    table = np.asarray(table, np.float64)
    color = np.asarray(color, np.float64)
    curved = np.stack(
        [_curve_read(table[:, k], min_x, max_x, extrapolate, color[..., k]) for k in range(3)],
        axis=-1,
    )
    t = np.asarray(factor, np.float64)[..., None]
    return (1.0 - t) * color + t * curved


def node_float_curve(table, min_x, max_x, extrapolate, value, factor) -> np.ndarray:
    """Twin of the generated Float Curve code (Cycles' svm_node_curve)."""
    table = np.asarray(table, np.float64).reshape(-1)
    value = np.asarray(value, np.float64)
    t = np.asarray(factor, np.float64)
    return (1.0 - t) * value + t * _curve_read(table, min_x, max_x, extrapolate, value)


def node_vector_math(op, a, b, scale=1.0) -> np.ndarray:
    """Twin of node_vector_math (vector results) and node_vector_math_value (DOT_PRODUCT,
    LENGTH, DISTANCE: a value per point)."""
    assert op in VECTOR_MATH_OPS, op
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    scale = np.asarray(scale, np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        if op == "DIVIDE":
            return np.where(b != 0.0, a / np.where(b != 0.0, b, 1.0), 0.0)
        if op == "NORMALIZE":
            n = np.linalg.norm(a, axis=-1, keepdims=True)
            return np.where(n != 0.0, a / np.where(n != 0.0, n, 1.0), 0.0)
    simple = {
        "ADD": lambda: a + b,
        "SUBTRACT": lambda: a - b,
        "MULTIPLY": lambda: a * b,
        "SCALE": lambda: a * scale[..., None] if scale.ndim else a * scale,
        "CROSS_PRODUCT": lambda: np.cross(a, b),
        "ABSOLUTE": lambda: np.abs(a),
        "MINIMUM": lambda: np.minimum(a, b),
        "MAXIMUM": lambda: np.maximum(a, b),
        "FLOOR": lambda: np.floor(a),
        "FRACTION": lambda: a - np.floor(a),
        "DOT_PRODUCT": lambda: np.sum(a * b, axis=-1),
        "LENGTH": lambda: np.linalg.norm(a, axis=-1),
        "DISTANCE": lambda: np.linalg.norm(a - b, axis=-1),
    }
    return simple[op]()


def euler_to_matrix(e) -> np.ndarray:
    """Twin of euler_to_matrix: XYZ Euler (Blender's), R = Rz Ry Rx, (..., 3, 3)."""
    e = np.asarray(e, np.float64)
    cx, cy, cz = (np.cos(e[..., k]) for k in range(3))
    sx, sy, sz = (np.sin(e[..., k]) for k in range(3))
    rows = [
        [cy * cz, sy * sx * cz - cx * sz, sy * cx * cz + sx * sz],
        [cy * sz, sy * sx * sz + cx * cz, sy * cx * sz - sx * cz],
        [-sy, cy * sx, cy * cx],
    ]
    return np.stack([np.stack(r, -1) for r in rows], -2)


def node_mapping(kind, v, location, rotation, scale) -> np.ndarray:
    """Twin of node_mapping (Cycles' svm_mapping), kind in material_ir.MAPPING_TYPES."""
    v, location, scale = (np.asarray(a, np.float64) for a in (v, location, scale))
    R = euler_to_matrix(rotation)

    def safe_div(a, b):
        return np.where(b != 0.0, a / np.where(b != 0.0, b, 1.0), 0.0)

    if kind == "POINT":
        return np.einsum("...ij,...j->...i", R, v * scale) + location
    if kind == "TEXTURE":
        return safe_div(np.einsum("...ji,...j->...i", R, v - location), scale)
    if kind == "VECTOR":
        return np.einsum("...ij,...j->...i", R, v * scale)
    from .guards import safe_normalize

    return safe_normalize(np.einsum("...ij,...j->...i", R, safe_div(v, scale)))


def node_map_to_sphere(co) -> np.ndarray:
    """Twin of node_map_to_sphere (Cycles' texco_remap_square and map_to_sphere)."""
    co = (np.asarray(co, np.float64) - 0.5) * 2.0
    length = np.linalg.norm(co, axis=-1)
    on_axis = (co[..., 0] == 0.0) & (co[..., 1] == 0.0)
    u = np.where(on_axis, 0.0, 0.5 - np.arctan2(co[..., 0], co[..., 1]) / (2.0 * np.pi))
    with np.errstate(divide="ignore", invalid="ignore"):
        v = 1.0 - np.arccos(np.clip(co[..., 2] / length, -1.0, 1.0)) / np.pi
    zero = length <= 0.0
    return np.stack([np.where(zero, 0.0, u), np.where(zero, 0.0, v)], -1)


def node_map_to_tube(co) -> np.ndarray:
    """Twin of node_map_to_tube (Cycles' texco_remap_square and map_to_tube)."""
    co = (np.asarray(co, np.float64) - 0.5) * 2.0
    length = np.hypot(co[..., 0], co[..., 1])
    safe = np.where(length > 0.0, length, 1.0)
    u = (1.0 - np.arctan2(co[..., 0] / safe, co[..., 1] / safe) / np.pi) * 0.5
    v = (co[..., 2] + 1.0) * 0.5
    zero = length <= 0.0
    return np.stack([np.where(zero, 0.0, u), np.where(zero, 0.0, v)], -1)


def node_box_weights(N, blend) -> np.ndarray:
    """Twin of node_box_weights (Cycles' svm_node_tex_image_box)."""
    N = np.abs(np.asarray(N, np.float64))
    N = N / np.maximum(N.sum(-1, keepdims=True), 1e-30)
    x, y, z = N[..., 0], N[..., 1], N[..., 2]
    limit = 0.5 * (1.0 + blend)
    w = np.zeros(N.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        cx = (x > limit * (x + y)) & (x > limit * (x + z))
        cy = ~cx & (y > limit * (x + y)) & (y > limit * (y + z))
        cz = ~cx & ~cy & (z > limit * (x + z)) & (z > limit * (y + z))
        rest = ~(cx | cy | cz)
        w[cx, 0], w[cy, 1], w[cz, 2] = 1.0, 1.0, 1.0
        if blend > 0.0:
            e1 = rest & (z < (1.0 - limit) * (y + x))
            e2 = rest & ~e1 & (x < (1.0 - limit) * (y + z))
            e3 = rest & ~e1 & ~e2 & (y < (1.0 - limit) * (x + z))
            mid = rest & ~e1 & ~e2 & ~e3
            a = np.clip((x / (x + y) - 0.5 * (1.0 - blend)) / blend, 0.0, 1.0)
            w[e1, 0], w[e1, 1] = a[e1], 1.0 - a[e1]
            b = np.clip((y / (y + z) - 0.5 * (1.0 - blend)) / blend, 0.0, 1.0)
            w[e2, 1], w[e2, 2] = b[e2], 1.0 - b[e2]
            c = np.clip((x / (x + z) - 0.5 * (1.0 - blend)) / blend, 0.0, 1.0)
            w[e3, 0], w[e3, 2] = c[e3], 1.0 - c[e3]
            w[mid] = ((2.0 - limit) * N[mid] + (limit - 1.0)) / (2.0 * limit - 1.0)
        else:
            w[rest, 0] = 1.0
    return w


def node_box_uv(axis, co, N) -> np.ndarray:
    """Twin of node_box_uv."""
    co, N = np.asarray(co, np.float64), np.asarray(N, np.float64)
    if axis == 0:
        return np.stack([np.where(N[..., 0] < 0.0, 1.0 - co[..., 1], co[..., 1]), co[..., 2]], -1)
    if axis == 1:
        return np.stack([np.where(N[..., 1] > 0.0, 1.0 - co[..., 0], co[..., 0]), co[..., 2]], -1)
    return np.stack([np.where(N[..., 2] > 0.0, 1.0 - co[..., 1], co[..., 1]), co[..., 0]], -1)
