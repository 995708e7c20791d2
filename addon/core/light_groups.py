"""Light groups (the view layer's `lightgroups`, Cycles' "Combined_<name>" passes): a group's
pass is the frame lit by the group's lights only, with the world's light and background where
the world is in the group and the emission of the group's objects, as Cycles' film writes each
contribution to the pass of its light's, world's or emitter's group (kernel/film/light_passes.h).

Lucent draws a group's pass beside the colour where it can (`in_pass_groups`): the surface
shaders sum each group's lights apart as they sum every light, and shade each group's pass from
its sums as they shade the colour from theirs (shaders/surface/surface_frag.glsl); the passes
are accumulated over the AA samples as the colour is. Where it cannot (no framebuffer room left,
shading per vertex or once a pixel, the light table's culled far field mixing every group's
lights), a group's pass is another render of the frame from a copy of the snapshot
(`group_snapshot`): the other lights kept at zero intensity (so the shadow atlas keeps its
layers and is reused), the world black where it is in another group, the other objects'
materials without emission. Either way the pass has no post-processing (as Cycles', which the
compositor's Glare has not touched), so the groups add up to Combined without bloom or grading.
"""

from dataclasses import dataclass, replace

import numpy as np

from .limits import FRAMEBUFFER_COLORS_MAX
from .post.post_options import without_post
from .scene_data import WorldData
from .shader_sources import light_index_function

PASS_PREFIX = "Combined_"  # Cycles' name of a light group's pass: Combined_<group>
NO_GROUP = -1  # a light, world or emission in none of the groups drawn beside the colour


@dataclass(frozen=True)
class LightGroupOutputs:
    """What a surface shader needs to write `count` light groups' passes beside its colour:
    each of the frame's lights' pass (NO_GROUP: none), the world's and, for a surface that
    emits, its object's (a variant per group it emits in; NO_GROUP otherwise)."""

    count: int
    of_lights: tuple = ()
    world: int = NO_GROUP
    emission: int = NO_GROUP

    def defines(self) -> dict:
        return {
            "LUCENT_LIGHT_GROUPS": str(self.count),
            "LUCENT_GROUP_WORLD": str(self.world),
            "LUCENT_GROUP_EMISSION": str(self.emission),
        }

    def glsl(self) -> str:
        """`light_group_of(i)`: light i's pass (shading.glsl LIGHT_GROUP_ADD), a constant
        where the light list is unrolled, a few comparisons in the loop; and
        `write_light_groups`: each group's radiance into its output, right after the colour,
        alpha alike (a blended surface blends onto each as onto the colour)."""
        writes = "".join(
            f"  out_group_{k} = vec4(radiance[{k}], alpha);\n" for k in range(self.count)
        )
        return (
            light_index_function("light_group_of", self.of_lights, NO_GROUP)
            + "#ifdef GPU_FRAGMENT_SHADER\n"
            "void write_light_groups(vec3 radiance[LUCENT_LIGHT_GROUPS], float alpha)\n"
            f"{{\n{writes}}}\n#endif\n"
        )


def in_pass_groups(snapshot, settings, frame) -> tuple:
    """The light groups the frame's own surface passes draw beside the colour, in the view
    layer's order: as many as its framebuffer has room for after the colour, the material
    passes and the AOVs, where every surface is shaded per pixel at every AA sample and the
    lights are the light block's (the light table's far field sums every group's culled
    lights in one). The others are rendered apart (final_render.py)."""
    groups = settings.light_groups
    if not groups or settings.aa_shading == "PIXEL" or frame.lights.table:
        return ()
    if any(_shaded_per_vertex(m) for m in snapshot.materials.values()):
        return ()
    room = FRAMEBUFFER_COLORS_MAX - 1 - len(frame.material_passes) - len(frame.aovs)
    return tuple(groups[: max(room, 0)])


def _shaded_per_vertex(material) -> bool:
    """Flat, Gouraud or hybrid: the vertex stage sums the lights (one sum, not a group's)."""
    per_vertex = material.principled is None and material.shading_method != "PER_PIXEL"
    return per_vertex or (material.second is not None and _shaded_per_vertex(material.second))


def group_outputs(snapshot, groups) -> LightGroupOutputs | None:
    """The frame's LightGroupOutputs for `groups` (in_pass_groups), without an emission."""
    if not groups:
        return None
    return LightGroupOutputs(
        count=len(groups),
        of_lights=tuple(_index(groups, light.light_group) for light in snapshot.lights),
        world=_index(groups, snapshot.world.light_group),
    )


def with_emission_group(outputs, groups, instance, material):
    """`outputs` for a draw of `instance` with `material`: its emission's group where it
    emits."""
    if outputs is None or material is None or not _emits(material):
        return outputs
    return replace(outputs, emission=_index(groups, instance.light_group))


def _index(groups, group) -> int:
    return groups.index(group) if group and group in groups else NO_GROUP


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
        light_groups=(),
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
