"""A sun inside an HDRI taken out of the world as a shadowed light (world.sun_threshold,
core/world/world_sun.py), against Cycles rendering the HDRI itself (max bounces 0): the
city HDRI's sun casts the comparison scene's shadows; Principled spheres under the city and
sunrise HDRIs meet the issue's targets; the bake is made again for a new threshold, not for
a new angle; Use Shadow off plans no shadow map; the panel draws what Lucent reads."""

import json
from types import SimpleNamespace

import numpy as np
import pytest

from devkit.builders import empty_scene
from devkit.panels import PanelRecorder
from devkit.principled_scene import per_sphere_errors
from devkit.render_io import render_passes
from devkit.soft_shadow_scene import region_error
from devkit.world_scene import SPHERES, hdri_spheres_scene, render_world_pair
from devkit.world_sun_scene import build, cycles_reference, render_engine
from lucent.final_render import final_renderer


@pytest.mark.slow
def test_an_hdris_sun_casts_shadows_like_cycles(tmp_path):
    """Inside Cycles' shadowed region (city HDRI, Cycles 256 spp): with the sun taken out
    (threshold 10, Blender's default) and Lucent's occlusion (Sky Maps) of the rest, measured
    2.6 %; without the sun, occlusion alone, 5.2 % (docs/WORLD.md for more HDRIs)."""
    reference, region = cycles_reference(tmp_path, "city", 256)
    assert region.sum() > 500
    with_sun = render_engine(tmp_path, "city", world_occlusion=True)
    without = render_engine(tmp_path, "city", threshold=0.0, world_occlusion=True)
    shadowed, unshadowed = (region_error(x, reference, region) for x in (with_sun, without))
    print(f"shadowed region: sun {100 * shadowed:.1f} %, no sun {100 * unshadowed:.1f} %")
    assert shadowed < 0.05 and shadowed < 0.7 * unshadowed
    assert np.all(np.isfinite(with_sun))


@pytest.mark.slow
@pytest.mark.parametrize("hdri, suns", [("city", 1), ("sunrise", 1), ("interior", 4)])
def test_spheres_under_an_hdri_with_suns_match_cycles(tmp_path, hdri, suns):
    """The issue's targets (mean <= 3 %, worst sphere <= 6 %) on the two HDRIs with the
    strongest suns, which the maps alone miss on the metals, and on the interior with its
    four brightest lamps as lights. Cycles 256 spp, 8 AA: measured city 1.64 / 2.96 %
    (4.12 / 10.6 % without the sun), sunrise 1.34 / 2.26 % (7.04 / 17.8 %), interior
    2.68 / 3.67 % (4.95 / 10.9 % with one sun, 5.49 / 12.9 % with none)."""
    names = tuple(SPHERES)

    def build(engine):
        scene = hdri_spheres_scene(hdri, names)(engine)
        scene.lucent.world_suns = suns
        return scene

    cycles, lucent = render_world_pair(build, tmp_path, 256, aa_samples=8)
    errors = per_sphere_errors(lucent, cycles["Combined"], cycles["Object Index"], names)
    print({n: f"{100 * e:.2f} %" for n, e in errors.items()})
    assert np.mean(list(errors.values())) < 0.03 and max(errors.values()) < 0.06


def _frame_passes(scene, tmp_path, name):
    render_passes(scene, tmp_path, name)
    stats = json.loads((tmp_path / "stats.jsonl").read_text().splitlines()[-1])
    return [p["name"] for p in stats["passes"] + stats["skipped"]]  # planned: run or reused


def _shadow_maps(names) -> int:
    return sum(name.startswith("shadow[") for name in names)


def test_the_sun_is_baked_once_and_casts_shadow_maps(tmp_path, monkeypatch):
    monkeypatch.setenv("LUCENT_STATS", str(tmp_path / "stats.jsonl"))
    scene = build("LUCENT", "city", size=(48, 32))
    scene.lucent.aa_samples = 1
    bake = final_renderer().world_bake
    assert _shadow_maps(_frame_passes(scene, tmp_path, "sun")) > 0
    assert bake.suns and bake.suns[0].irradiance.min() > 1.0
    made = bake.count
    scene.world.sun_angle = 0.05  # the light's shape, not the bake's
    _frame_passes(scene, tmp_path, "angle")
    assert bake.count == made
    stats = json.loads((tmp_path / "stats.jsonl").read_text().splitlines()[-1])
    assert stats["world_suns"] == 1 and stats["world_bake_ms"] == 0.0  # kept, not made
    scene.world.use_sun_shadow = False
    assert _shadow_maps(_frame_passes(scene, tmp_path, "no_shadow")) == 0
    scene.world.sun_threshold = 0.0
    _frame_passes(scene, tmp_path, "no_sun")
    assert bake.count == made + 1 and bake.suns == []


def test_redraws_of_one_snapshot_share_its_copy_with_the_suns():
    """The suns are added to a copy of the snapshot; a redraw of the same snapshot (the
    viewport's next sample) gets the same copy, so what planning derives and keeps in it
    (the light grid, SceneSnapshot.derived) is not derived again; a new snapshot a new copy."""
    import bpy

    from devkit.gpu_probe import run_on_gpu
    from lucent.core.plan import texture_levels
    from lucent.core.renderer import Renderer
    from lucent.snapshot import SnapshotBuilder
    from lucent.snapshot.builder import render_settings

    build("LUCENT", "city", size=(16, 16))

    def job():
        depsgraph = bpy.context.evaluated_depsgraph_get()
        settings = render_settings(depsgraph.scene, depsgraph.view_layer_eval)
        renderer = Renderer()
        try:
            bake, copies = renderer.world_bake, []
            for snapshot in [SnapshotBuilder().build(depsgraph)] * 2 + [
                SnapshotBuilder().build(depsgraph)
            ]:
                levels = texture_levels(snapshot, settings)[0]
                copies.append(bake.with_sun(snapshot, settings, levels)[0])
            return [len(c.lights) for c in copies], copies[0] is copies[1], copies[1] is copies[2]
        finally:
            renderer.free()

    lights, same, other = run_on_gpu(job)
    assert lights == [1, 1, 1] and same and not other


def test_world_sun_panel_draws_what_lucent_reads():
    import lucent.ui as ui

    scene = empty_scene(8, 8)
    panel = ui.LUCENT_PT_world_sun
    assert "LUCENT" in panel.COMPAT_ENGINES and panel.bl_context == "world"
    body = []
    context = SimpleNamespace(world=scene.world, scene=scene)
    panel.draw(SimpleNamespace(layout=PanelRecorder(body)), context)
    assert body == ["sun_threshold", "world_suns", "sun_angle", "use_sun_shadow"]
