"""A light group's snapshot (lucent/core/light_groups.py), without Blender: what the group
alone lights, and nothing of the scene's own data changed."""

from dataclasses import replace

import numpy as np

from lucent.core.light_groups import group_settings, group_snapshot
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
