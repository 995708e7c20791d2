"""Light groups (issue 13; core/light_groups.py): each of the view layer's groups written as
Cycles writes it, "Combined_<group>": the light of the group's lights, the emission of its
objects and the world where the world is in it."""

import bpy
import numpy as np
import pytest

from devkit.builders import add_light, degrees
from devkit.comparison_scene import (
    LIGHT_CASES,
    WORLD,
    build_scene,
    comparison_mask,
    relative_error_stats,
    setup_cycles,
)
from devkit.image_masks import dilate
from devkit.render_io import render_passes

GROUPS = ("key", "fill")


def _grouped_scene(engine):
    """The comparison scene under a coloured point light ("key", with the emitting cube) and a
    sun ("fill", with the world); no shadows."""
    scene = build_scene(engine, light=LIGHT_CASES["point"][0], world=WORLD)
    sun = add_light("SUN", energy=1.5, rotation=degrees(35, 15, 0), angle=0.0)
    sun.data.use_shadow = False
    cube = bpy.data.objects["Cube"]
    principled = cube.active_material.node_tree.nodes["Principled BSDF"]
    principled.inputs["Emission Color"].default_value = (0.2, 0.9, 0.4, 1.0)
    principled.inputs["Emission Strength"].default_value = 0.5
    # Cycles' emitters light the others, even at max bounces 0 with their emission sampling
    # off (measured: +0.0155 green on the ground); Lucent's do not. The cube is kept out of
    # the others' diffuse and glossy rays.
    cube.visible_diffuse = cube.visible_glossy = False
    layer = scene.view_layers[0]
    for group in GROUPS:
        layer.lightgroups.add(name=group)
    bpy.data.objects["Point"].lightgroup = cube.lightgroup = "key"
    sun.lightgroup = scene.world.lightgroup = "fill"
    return scene


@pytest.mark.slow
def test_light_groups_match_cycles_and_add_up_to_combined(tmp_path):
    # Cycles picks one of the lights (and the world) a sample: 256 samples leave ~1 % noise.
    cycles = render_passes(setup_cycles(_grouped_scene("CYCLES"), 256), tmp_path, "cycles")
    scene = _grouped_scene("LUCENT")
    scene.lucent.aa_samples = 1  # pixel centres, as Cycles' point filter
    lucent = render_passes(scene, tmp_path, "lucent")
    key, fill = (f"Combined_{g}" for g in GROUPS)
    assert {key, fill} <= set(lucent)
    # The key group: the point light and the cube's emission, against Cycles' pass.
    mask = comparison_mask(cycles[key], cycles["Depth"], cycles["Normal"])
    stats = relative_error_stats(lucent[key], cycles[key], mask)
    print(f"\nCombined_key against Cycles: {stats}")
    assert stats["pixels"] > 2000 and stats["mean"] < 0.01 and stats["p95"] < 0.03
    cube = np.rint(cycles["Object Index"]) == 1
    emitted = np.array([0.1, 0.45, 0.2])  # the cube's emission, which only "key" holds
    assert (lucent[key][..., :3][mask & cube] >= emitted - 1e-4).all()
    assert (lucent[fill][..., :3][mask & cube] < lucent[key][..., :3][mask & cube]).any()
    # The fill group: the world seen behind the scene is in it, and in it alone.
    sky = cycles["Depth"] > 1e9
    sky &= ~dilate(~sky, 1)  # not beside a silhouette
    world = np.array(WORLD[0]) * WORLD[1]
    assert sky.sum() > 20
    assert np.abs(lucent[fill][..., :3][sky] - world).max() < 1e-5
    assert np.abs(cycles[fill][..., :3][sky] - world).max() < 1e-3
    assert np.abs(lucent[key][..., :3][sky]).max() == 0.0
    # Every light, emitter and the world in one group each: the groups add up to Combined.
    total = lucent[key][..., :3] + lucent[fill][..., :3]
    assert np.abs(total - lucent["Combined"][..., :3]).max() < 1e-5 * lucent["Combined"].max()


def test_the_light_group_fields_are_shown_for_lucent():
    """Blender's Light Groups panel is shown for Lucent; the object's and the world's Light
    Group (Cycles draws them in its own panels) in Lucent's."""
    from types import SimpleNamespace

    import lucent.ui_light_groups as ui_light_groups
    from devkit.panels import PanelRecorder

    scene = _grouped_scene("LUCENT")
    assert "LUCENT" in bpy.types.VIEWLAYER_PT_layer_passes_lightgroups.COMPAT_ENGINES
    for panel, owner in (
        (ui_light_groups.LUCENT_PT_object_light_group, {"object": bpy.data.objects["Cube"]}),
        (ui_light_groups.LUCENT_PT_world_light_group, {"world": scene.world}),
    ):
        body = []
        context = SimpleNamespace(view_layer=scene.view_layers[0], engine="LUCENT", **owner)
        assert panel.poll(context)
        panel.draw(SimpleNamespace(layout=PanelRecorder(body), owner=panel.owner), context)
        assert body == ["lightgroup in lightgroups", "operator:scene.view_layer_add_lightgroup"]


def test_the_frames_own_plan_and_warnings_survive_its_light_groups(tmp_path, monkeypatch, capsys):
    """The stats and warnings are the frame's own, not its last light group's render's."""
    import json

    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    scene = _grouped_scene("LUCENT")
    scene.lucent.aa_samples = 1
    layer = scene.view_layers[0]
    layer.use_pass_normal = True
    for k in range(6):  # more AOVs than the framebuffer takes: the frame warns
        aov = layer.aovs.add()
        aov.name, aov.type = f"v{k}", "VALUE"
    passes = render_passes(scene, tmp_path, "stats")
    assert "Normal" in passes and "Combined_fill" in passes
    stats = json.loads(stats_file.read_text().splitlines()[-1])
    assert "data" in stats["plan"]  # the frame's data pass, which a group's render lacks
    assert [p["name"] for p in stats["passes"]].count("light_group[key]") == 1
    assert "shader AOVs are written" in capsys.readouterr().out


def _hdri_blended_holdout(scene):
    """The forest HDRI as the world (its sun taken out into the world's group), the sphere
    half transparent (blended) and a holdout box in front of the cube."""
    from devkit.builders import add_cube, diffuse_material
    from devkit.world_scene import set_world_hdri

    set_world_hdri(scene, "forest", strength=0.5)
    veil = diffuse_material("Veil", (0.5, 0.6, 0.7), principled=True)
    veil.node_tree.nodes["Principled BSDF"].inputs["Alpha"].default_value = 0.5
    veil.surface_render_method = "BLENDED"
    bpy.data.objects["Sphere"].active_material = veil
    add_cube(size=0.3, location=(-0.6, -0.4, 0.3)).is_holdout = True


@pytest.mark.parametrize("dressed", [False, True], ids=["lambert", "hdri_blended_holdout"])
def test_groups_drawn_beside_the_colour_are_the_groups_rendered_apart(
    tmp_path, monkeypatch, dressed
):
    """The groups drawn in the frame's own surface passes (core/light_groups.in_pass_groups,
    accumulated over the AA samples as the colour) are the passes of the groups rendered
    apart, which a framebuffer full of AOVs forces; both add up to Combined."""
    import json

    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    images = {}
    for way, aovs in (("beside", 0), ("apart", 5)):
        scene = _grouped_scene("LUCENT")
        if dressed:
            _hdri_blended_holdout(scene)
        scene.lucent.aa_samples = 4
        for k in range(aovs):  # every colour target beside the colour taken
            aov = scene.view_layers[0].aovs.add()
            aov.name, aov.type = f"v{k}", "VALUE"
        images[way] = render_passes(scene, tmp_path, way)
        passes = [p["name"] for p in json.loads(stats_file.read_text().splitlines()[-1])["passes"]]
        renders_apart = [p for p in passes if p.startswith("light_group[")]
        assert renders_apart == (
            [] if way == "beside" else ["light_group[key]", "light_group[fill]"]
        )
    beside, apart = images["beside"], images["apart"]
    scale = apart["Combined"][..., :3].max()
    for group in GROUPS:
        name = f"Combined_{group}"
        difference = np.abs(beside[name][..., :3] - apart[name][..., :3]).max() / scale
        print(f"\n{name} beside the colour against apart: {difference:.2e} of the peak")
        assert difference < 1e-5
        assert apart[name][..., :3].max() > 0.05 * scale  # each group holds light
    assert np.abs(beside["Combined"] - apart["Combined"]).max() == 0.0
    total = beside["Combined_key"][..., :3] + beside["Combined_fill"][..., :3]
    assert np.abs(total - beside["Combined"][..., :3]).max() < 1e-5 * scale
