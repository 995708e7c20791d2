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
LIGHTS_PER_LAYER = 4  # one a channel of an RGBA32F layer
# The filter's turns a pixel's lookup averages (of its AA samples' turns). Against Cycles in
# the shadowed region of the soft-shadow scenes (point light r 0.6 / 1.5 m area light, 8 AA;
# every sample: 10.92 / 7.94 %): 1 turn 12.16 / 10.22 %, 2 11.60 / 9.23 %, 4 11.21 / 8.56 %,
# 8 10.92 / 7.94 % (docs/SHADOWS.md "Once a pixel"); each turn is one more lookup a pixel.
VISIBILITY_TURNS = 4


@dataclass(frozen=True, kw_only=True)
class ShadowVisibilityNode(PassNode):
    """Each light's shadow at the pixels' centres, layer by layer."""

    kind = "shadow_visibility"
    layers: int
    turns: int


def evaluates_once(frame, settings, camera) -> bool:
    """Whether the frame reads its shadow maps once a pixel: asked for, with maps, more than one
    sample seeing through one point (not through a lens, not shaded once a pixel already), no
    screen-space masks (volumes, planar: each sample's own) and the lights in the light
    block (the visibility's layers index them)."""
    through_lens = camera.lens is not None and settings.dof_gather is None
    return (
        settings.shadow_evaluation == "PIXEL"
        and bool(frame.shadows.layers)
        and int(settings.aa_samples) > 1
        and settings.aa_shading != "PIXEL"
        and not through_lens
        and frame.volumes is None
        and frame.planar is None
        and not frame.lights.table
    )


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
    graph.declare(SHADOW_VISIBILITY, TargetSpec("RGBA32F", persistent=True))
    lights = int(frame.light_count)
    graph.add(
        ShadowVisibilityNode(
            name="shadow_visibility",
            reads=(DATA_NORMAL, DATA_POSITION, SHADOW_ATLAS),
            writes=(SHADOW_VISIBILITY,),
            layers=max(1, -(-lights // LIGHTS_PER_LAYER)),
            turns=min(VISIBILITY_TURNS, graph.samples),
        )
    )
