"""Light groups (the view layer's `lightgroups`, Cycles' "Combined_<name>" passes): a group's
pass is the frame lit by the group's lights only, with the world's light and background where
the world is in the group and the emission of the group's objects, as Cycles' film writes each
contribution to the pass of its light's, world's or emitter's group (kernel/film/light_passes.h).

Lucent draws a group's pass as another render of the frame from a copy of the snapshot: the
other lights kept at zero intensity (so the shadow atlas keeps its layers and is reused), the
world black where it is in another group, the other objects' materials without emission. The
pass has no post-processing (as Cycles', which the compositor's Glare has not touched), so the
groups add up to Combined without bloom or grading.
"""

from dataclasses import replace

import numpy as np

from .post.post_options import without_post
from .scene_data import WorldData

PASS_PREFIX = "Combined_"  # Cycles' name of a light group's pass: Combined_<group>


def group_pass_name(group: str) -> str:
    return PASS_PREFIX + group


def requested_light_groups(view_layer) -> tuple:
    """The names of the view layer's light groups, in its order (none before Blender 3.2)."""
    return tuple(group.name for group in getattr(view_layer, "lightgroups", ()))


def group_snapshot(snapshot, group: str):
    """`snapshot` as `group` alone lights it: the other lights at zero intensity, the world
    black unless it is in the group, the other objects' materials without emission."""
    lights = [
        light if light.light_group == group else replace(light, intensity=np.zeros(3))
        for light in snapshot.lights
    ]
    world = snapshot.world
    if world.light_group != group:
        world = WorldData(color=np.zeros(3), camera_visible=world.camera_visible)
    materials = dict(snapshot.materials)
    instances = []
    for instance in snapshot.instances:
        if instance.light_group != group:
            instance = replace(instance, materials=_dark_slots(instance.materials, materials))
        instances.append(instance)
    return snapshot.replace(lights=lights, world=world, materials=materials, instances=instances)


def group_settings(settings):
    """A group's render: its colour only (no data passes, no post-processing)."""
    return replace(
        without_post(settings),
        data_passes=(),
        mist=None,
        cryptomatte=None,
        aovs=(),
        vector_motion=None,
        use_depth_pass=False,
    )


def _dark_slots(slots, materials) -> tuple:
    """The slots' material keys, each emitting material replaced (in `materials`) by its copy
    without emission."""
    out = []
    for key in slots:
        material = materials.get(key) if key is not None else None
        if material is None or not _emits(material):
            out.append(key)
            continue
        dark_key = f"{key}\x00no emission"
        if dark_key not in materials:
            materials[dark_key] = without_emission(material, dark_key)
        out.append(dark_key)
    return tuple(out)


def _emits(material) -> bool:
    principled = material.principled
    own = principled is not None and (
        principled.emission_strength != 0.0
        or any(c != 0.0 for c in principled.emission)
        or any(name == "emission_strength" for name, _g in material.input_graphs)
    )
    return own or (material.second is not None and _emits(material.second))


def without_emission(material, key: str):
    """A copy of `material` (and of a mixed second shader) that emits nothing."""
    principled = material.principled
    if principled is not None:
        principled = replace(principled, emission=(0.0, 0.0, 0.0), emission_strength=0.0)
    second = material.second
    if second is not None:
        second = without_emission(second, second.key)
    return replace(
        material,
        key=key,
        principled=principled,
        emission_graph=None,
        input_graphs=tuple((n, g) for n, g in material.input_graphs if n != "emission_strength"),
        second=second,
    )
