"""Soft shadows against Cycles: the comparison scene (a sphere and a cube on a plane) under a
light with a size, compared inside the shadowed region only, where penumbrae are.

The region is where Cycles' shadowed render is below 98 % of its unshadowed one; the error is
mean |Y_test - Y_cycles| / mean Y_cycles over it. Used by blend_tests/render/test_shadow_maps.py
and scripts/soft_shadow_report.py (docs/SHADOWS.md "Soft shadows").
"""

import numpy as np

from devkit.comparison_scene import build_scene, render_cycles, render_lucent
from devkit.render_io import render_passes

SIZE = (192, 128)
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])
CASES = {
    # A point light of 0.6 m radius 3 m up: penumbrae ~0.4 m wide behind the sphere.
    "point_r0.6": {
        "kind": "POINT",
        "energy": 400.0,
        "location": (1.5, -1.5, 3.0),
        "shadow_soft_size": 0.6,
    },
    # A 1.5 m square area light at the same place, aimed at the objects.
    "area_1.5m": {
        "kind": "AREA",
        "energy": 400.0,
        "location": (1.5, -1.5, 3.0),
        "target": (0.0, 0.3, 0.0),
        "size": 1.5,
    },
}


def luminance(rgb) -> np.ndarray:
    return rgb[..., :3].astype(np.float64) @ LUMINANCE


def cycles_reference(folder, case, samples, size=SIZE):
    """(Cycles' shadowed render, the shadowed-region mask)."""
    light = CASES[case]
    shadowed = render_cycles(folder, samples, light=light, shadows=True, size=size)["Combined"]
    free = render_cycles(folder, 64, light=light, shadows=False, size=size)["Combined"]
    y_shadowed, y_free = luminance(shadowed), luminance(free)
    region = (y_shadowed < 0.98 * y_free) & (y_free > 1e-4)
    return shadowed, region


def render_engine(folder, case, engine="LUCENT", size=SIZE, **lucent):
    """`engine`'s render of the case with shadows, unfiltered like the reference (8 AA samples;
    Lucent's other settings from `lucent`: shadow_filter...)."""
    kw = dict(light=CASES[case], shadows=True, size=size)
    if engine == "LUCENT":
        return render_lucent(folder, 8, 0.0, lucent, **kw)["Combined"]
    scene = build_scene(engine, **kw)
    scene.render.filter_size = 0.0
    scene.eevee.taa_render_samples = 64
    return render_passes(scene, folder, engine.lower())["Combined"]


def region_error(test, reference, region) -> float:
    y_test, y_ref = luminance(test)[region], luminance(reference)[region]
    return float(np.abs(y_test - y_ref).mean() / y_ref.mean())
