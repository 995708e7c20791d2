"""A bundled outdoor HDRI's sun casting shadows, against Cycles: the comparison scene (a sphere
and a cube on a plane) lit by the HDRI alone.

The shadowed region is where Cycles' render is below 98 % of its render with the cube and
sphere invisible to shadow rays; the error is soft_shadow_scene.region_error over it, and
over the whole frame. Used by blend_tests/render/test_world_sun.py and
scripts/world_sun_report.py (docs/WORLD.md "Suns inside HDRIs").
"""

import numpy as np

from devkit.comparison_scene import build_scene, setup_cycles
from devkit.render_io import render_passes
from devkit.soft_shadow_scene import luminance
from devkit.world_scene import set_world_hdri

SIZE = (192, 128)


def build(engine, hdri="city", size=SIZE, casters=True):
    """The scene under `hdri`; `casters` False: the cube and sphere cast no shadows."""
    scene = build_scene(engine, size=size, shadows=True)
    set_world_hdri(scene, hdri)
    for obj in scene.objects:
        if obj.type == "MESH" and obj.pass_index and not casters:
            obj.visible_shadow = False
    return scene


def cycles_reference(folder, hdri, samples, size=SIZE):
    """(Cycles' render, the shadowed-region mask)."""
    shadowed = render_passes(setup_cycles(build("CYCLES", hdri, size), samples), folder, "cycles")
    scene = setup_cycles(build("CYCLES", hdri, size, casters=False), 64)
    free = render_passes(scene, folder, "cycles_free")["Combined"]
    y_shadowed, y_free = luminance(shadowed["Combined"]), luminance(free)
    region = (y_shadowed < 0.98 * y_free) & (y_free > 1e-4)
    return shadowed["Combined"], region


def render_engine(folder, hdri, engine="LUCENT", size=SIZE, threshold=10.0, **lucent):
    """`engine`'s render with world.sun_threshold `threshold` (8 AA samples unfiltered for
    Lucent, its other settings from `lucent`; EEVEE 64 samples)."""
    scene = build(engine, hdri, size)
    scene.world.sun_threshold = threshold
    scene.render.filter_size = 0.0
    if engine == "LUCENT":
        scene.lucent.aa_samples = 8
        for name, value in lucent.items():
            setattr(scene.lucent, name, value)
    else:
        scene.eevee.taa_render_samples = 64
    return render_passes(scene, folder, engine.lower())["Combined"]


def frame_error(test, reference) -> float:
    y_test, y_ref = luminance(test), luminance(reference)
    return float(np.abs(y_test - y_ref).mean() / y_ref.mean())
