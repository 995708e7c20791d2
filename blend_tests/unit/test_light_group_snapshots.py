"""A light group's snapshot (lucent/core/light_groups.py), without Blender: what the group
alone lights, and nothing of the scene's own data changed."""

from dataclasses import replace

import numpy as np

from lucent.core.light_groups import (
    NO_GROUP,
    group_outputs,
    group_settings,
    group_snapshot,
    in_pass_groups,
    with_emission_group,
)
from lucent.core.scene_data import (
    InstanceData,
    LightData,
    MaterialData,
    PrincipledData,
    RenderSettings,
    SceneSnapshot,
    WorldData,
)


def _light(name, group):
    return LightData(
        kind="POINT",
        position=np.zeros(3),
        axis=np.array([0.0, 0.0, -1.0]),
        intensity=np.ones(3),
        name=name,
        light_group=group,
    )


def _snapshot():
    glow = MaterialData(key="Glow", principled=PrincipledData(emission=(2.0, 1.0, 0.5)))
    mixed = MaterialData(
        key="Mixed",
        principled=PrincipledData(),
        second=MaterialData(key="Mixed b", principled=PrincipledData(emission_strength=3.0)),
    )
    matte = MaterialData(key="Matte", principled=PrincipledData())
    instances = [
        InstanceData(mesh_key=("m",), matrix_world=np.eye(4), materials=keys, light_group=group)
        for keys, group in ((("Glow", None), "key"), (("Glow", "Matte"), ""), (("Mixed",), ""))
    ]
    return SceneSnapshot(
        instances=instances,
        materials={m.key: m for m in (glow, mixed, matte)},
        lights=[_light("Key", "key"), _light("Fill", "fill")],
        world=WorldData(color=np.full(3, 0.5), light_group="fill"),
    )


def test_a_group_keeps_its_own_lights_emitters_and_world():
    snapshot = _snapshot()
    key = group_snapshot(snapshot, "key")
    assert [float(light.intensity.max()) for light in key.lights] == [1.0, 0.0]
    assert len(key.lights) == len(snapshot.lights)  # the atlas keeps its layers
    assert key.world.is_black
    grouped, other, mixed = key.instances
    assert grouped.materials == ("Glow", None)
    dark = key.materials[other.materials[0]]
    assert other.materials[1] == "Matte"  # emits nothing: kept
    assert dark.principled.emission == (0.0, 0.0, 0.0) and dark.emission_graph is None
    dark_mixed = key.materials[mixed.materials[0]]
    assert dark_mixed.second.principled.emission_strength == 0.0
    fill = group_snapshot(snapshot, "fill")
    assert fill.world is snapshot.world
    assert [float(light.intensity.max()) for light in fill.lights] == [0.0, 1.0]


def test_the_scenes_own_snapshot_is_unchanged():
    snapshot = _snapshot()
    before = (
        [light.intensity.copy() for light in snapshot.lights],
        [i.materials for i in snapshot.instances],
        set(snapshot.materials),
    )
    group_snapshot(snapshot, "key")
    assert [light.intensity.tolist() for light in snapshot.lights] == [
        i.tolist() for i in before[0]
    ]
    assert [i.materials for i in snapshot.instances] == before[1]
    assert set(snapshot.materials) == before[2]
    assert snapshot.materials["Glow"].principled.emission == (2.0, 1.0, 0.5)


def test_a_groups_render_is_its_colour_alone():
    settings = replace(
        RenderSettings(),
        data_passes=("normal",),
        aovs=("aov",),
        use_depth_pass=True,
        color_grade="SEPIA",
        light_groups=("key",),
    )
    alone = group_settings(settings)
    assert alone.data_passes == () and alone.aovs == () and not alone.use_depth_pass
    assert alone.color_grade == "NONE" and alone.bloom is None
    assert alone.aa_samples == settings.aa_samples


def _frame(material_passes=(), aovs=(), table=False):
    from types import SimpleNamespace

    return SimpleNamespace(
        material_passes=material_passes, aovs=aovs, lights=SimpleNamespace(table=table)
    )


def test_groups_are_drawn_beside_the_colour_where_the_framebuffer_has_room():
    snapshot = _snapshot()
    settings = replace(RenderSettings(), light_groups=("key", "fill", "rim", "top", "back", "x"))
    assert in_pass_groups(snapshot, settings, _frame()) == settings.light_groups[:5]
    # The colour, two material passes and an AOV leave two targets.
    frame = _frame(material_passes=("diffuse_color", "emission"), aovs=("aov",))
    assert in_pass_groups(snapshot, settings, frame) == ("key", "fill")
    full = _frame(aovs=("a", "b", "c", "d", "e"))
    assert in_pass_groups(snapshot, settings, full) == ()
    assert in_pass_groups(snapshot, settings, _frame(table=True)) == ()  # one far field
    assert in_pass_groups(snapshot, replace(settings, aa_shading="PIXEL"), _frame()) == ()
    assert in_pass_groups(snapshot, replace(settings, light_groups=()), _frame()) == ()


def test_groups_are_rendered_apart_where_a_surface_is_shaded_per_vertex():
    snapshot = _snapshot()
    settings = replace(RenderSettings(), light_groups=("key",))
    for method in ("GOURAUD", "FLAT", "HYBRID"):
        thesis = MaterialData(key="Thesis", shading_method=method)
        shaded = snapshot.replace(materials={**snapshot.materials, "Thesis": thesis})
        assert in_pass_groups(shaded, settings, _frame()) == ()
    per_pixel = MaterialData(key="Thesis", shading_method="PER_PIXEL")
    shaded = snapshot.replace(materials={**snapshot.materials, "Thesis": per_pixel})
    assert in_pass_groups(shaded, settings, _frame()) == ("key",)


def test_a_draws_outputs_name_its_lights_world_and_emission_groups():
    snapshot = _snapshot()
    groups = ("fill", "key")
    outputs = group_outputs(snapshot, groups)
    assert outputs.count == 2 and outputs.of_lights == (1, 0) and outputs.world == 0
    assert outputs.emission == NO_GROUP
    glowing, other, mixed = snapshot.instances
    glow, matte = snapshot.materials["Glow"], snapshot.materials["Matte"]
    assert with_emission_group(outputs, groups, glowing, glow).emission == 1
    assert with_emission_group(outputs, groups, other, glow).emission == NO_GROUP  # in none
    assert with_emission_group(outputs, groups, glowing, matte) is outputs  # emits nothing
    assert with_emission_group(outputs, groups, glowing, None) is outputs
    mixed_material = snapshot.materials["Mixed"]
    keyed = replace(mixed, light_group="key")
    assert with_emission_group(outputs, groups, keyed, mixed_material).emission == 1
    assert group_outputs(snapshot, ()) is None
    # Light i's group as GLSL: only the lights in a group are named.
    assert "if (i == 0) {\n    return 1;" in outputs.glsl()
    assert "if (i == 1) {\n    return 0;" in outputs.glsl()
    alone = group_outputs(snapshot, ("rim",))
    assert alone.of_lights == (NO_GROUP, NO_GROUP) and "if (i ==" not in alone.glsl()
