"""The lights' shadows looked up once a pixel (Render > Shadows > Evaluate: Once a Pixel; issue
12 point 1, "one visibility evaluation per pixel and light rather than per AA sample"): before
the samples, each shadowed light's share reaching the surface each pixel's centre sees (the data
pass's position and normal there) into a layer of four lights, one a channel; every AA sample's
surfaces read it instead of looking the maps up. The maps are read `turns` times a pixel with
the filter's taps turned as that many samples turn them, so the pixel still averages more than
one set of taps. What is lost: a sample that sees another surface than its pixel's centre
(beside a silhouette) takes the centre's shadow, and the samples' other turns. Measured in
docs/SHADOWS.md "Once a pixel"."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec
from ..surface.data_plan import DATA_NORMAL, DATA_POSITION, DataPassNode
from ..surface.surface_plan import SCENE_DEPTH
from .map_plan import SHADOW_ATLAS

SHADOW_VISIBILITY = "shadow_visibility"  # kept by its pass: a layer of four lights each
LIGHTS_PER_LAYER = 4  # one a channel of a layer
# A share in [0, 1] needs no more: half floats hold it to 2^-11, below the filter's own steps
# (1/16 of its taps), in half the memory of 32-bit ones (16 layers for 64 shadowed lights).
VISIBILITY_FORMAT = "RGBA16F"
# The filter's turns a pixel's lookup averages (of its AA samples' turns). Against Cycles in
# the shadowed region of the soft-shadow scenes (point light r 0.6 / 1.5 m area light, 8 AA;
# every sample: 10.92 / 7.94 %): 1 turn 12.16 / 10.22 %, 2 11.60 / 9.23 %, 4 11.21 / 8.56 %,
# 8 10.92 / 7.94 % (docs/SHADOWS.md "Once a pixel"); each turn is one more lookup a pixel.
VISIBILITY_TURNS = 4


@dataclass(frozen=True, kw_only=True)
class ShadowVisibilityNode(PassNode):
    """Each shadowed light's shadow at the pixels' centres, four lights a layer."""

    kind = "shadow_visibility"
    layer_lights: tuple  # per layer, the light index of each channel (-1: none)
    turns: int


def shadow_slots(layout, light_count: int) -> tuple:
    """Each light's slot of the visibility (-1: no map), the lights with maps in order."""
    slots, slot = [], 0
    for index in range(light_count):
        if index in layout.first_layer:
            slots.append(slot)
            slot += 1
        else:
            slots.append(-1)
    return tuple(slots)


def layer_lights(slots) -> tuple:
    """Per layer of the visibility, the light of each of its four channels (-1: none)."""
    lights = [index for index, slot in enumerate(slots) if slot >= 0]  # in slot order
    lights += [-1] * (-len(lights) % LIGHTS_PER_LAYER)
    return tuple(
        tuple(lights[k : k + LIGHTS_PER_LAYER]) for k in range(0, len(lights), LIGHTS_PER_LAYER)
    )


def evaluates_once(frame, settings, camera, light_count: int) -> tuple:
    """Each of the frame's `light_count` lights' slot of the visibility (shadow_slots) where
    the frame reads its shadow maps once a pixel, else (): asked for, with maps, more than one
    sample seeing through one point (not through a lens, not shaded once a pixel already), no
    screen-space masks (volumes, planar: each sample's own) and the lights in the light
    block."""
    through_lens = camera.lens is not None and settings.dof_gather is None
    once = (
        settings.shadow_evaluation == "PIXEL"
        and bool(frame.shadows.layers)
        and int(settings.aa_samples) > 1
        and settings.aa_shading != "PIXEL"
        and not through_lens
        and frame.volumes is None
        and frame.planar is None
        and not frame.lights.table
    )
    return shadow_slots(frame.shadows, light_count) if once else ()


def plan_shadow_visibility(graph, frame, settings):
    if not frame.shadow_once or not frame.draws:
        return
    if not any(isinstance(node, DataPassNode) for node in graph.nodes):
        graph.declare(DATA_NORMAL, TargetSpec("RGBA32F"))
        graph.declare(DATA_POSITION, TargetSpec("RGBA32F"))
        graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
        graph.add(
            DataPassNode(name="data_passes", writes=(DATA_NORMAL, DATA_POSITION, SCENE_DEPTH))
        )
    graph.declare(SHADOW_VISIBILITY, TargetSpec(VISIBILITY_FORMAT, persistent=True))
    graph.add(
        ShadowVisibilityNode(
            name="shadow_visibility",
            reads=(DATA_NORMAL, DATA_POSITION, SHADOW_ATLAS),
            writes=(SHADOW_VISIBILITY,),
            layer_lights=layer_lights(frame.shadow_once),
            turns=min(VISIBILITY_TURNS, graph.samples),
        )
    )
