"""Whether and how a frame occludes its world light (issue 9, point 4; pure: planning reads
it, occlusion_pass.py runs it): once a frame, before the first AA sample, a depth pass at the
pixel centres and a GTAO pass (or, method Sky Maps, the sky maps of sky_plan.py read at each
pixel's point) into a screen-space visibility that every sample's surfaces
multiply the world's light by, in the screen-mask sampler slot after the shadow masks. Only
where the world lights anything, some surface is drawn and the setting is on.

Once, not per AA sample: occlusion is smooth across a pixel, and per sample (2 slices each)
it tripled a 960 x 540 frame here (0.57 -> 1.66 s) for no measurable gain over one pass of
more slices (docs/WORLD.md "Occlusion")."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec
from .sky_plan import SKY_ATLAS, plan_sky_maps

WORLD_OCCLUSION = "world_occlusion"  # R32F visibility, 1 open
OCCLUSION_DEPTH = "occlusion_depth"  # the frame's depth at the pixel centres, for GTAO


@dataclass(frozen=True, kw_only=True)
class WorldOcclusionNode(PassNode):
    kind = "world_occlusion"
    offset: tuple = (0.0, 0.0)  # the pixel centres


def occlusion_slot(frame, settings, anything_seen: bool) -> int:
    """The mask sampler slot the visibility takes (-1: no occlusion this frame), with a
    warning where the shadow masks already fill every slot."""
    if not settings.world_occlusion or frame.world == "NONE" or not anything_seen:
        return -1
    slot = len(frame.mask_lights)
    if slot >= frame.mask_slots:
        frame.warnings.append(
            f"world light is not occluded: {slot} shadow-volume or planar lights "
            "use every screen-mask slot"
        )
        return -1
    return slot


def plan_world_occlusion(graph, frame, settings, sample) -> tuple:
    """The occlusion passes (with the first sample); returns the visibility every sample's
    surfaces read."""
    if frame.world_occlusion < 0 or not frame.draws:
        return ()
    if sample == 0:
        reads = ()
        if frame.sky is not None:
            plan_sky_maps(graph, frame)
            reads = (SKY_ATLAS,)
        graph.declare(OCCLUSION_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
        graph.declare(WORLD_OCCLUSION, TargetSpec("R32F"))
        graph.add(
            WorldOcclusionNode(
                name="world_occlusion",
                reads=reads,
                writes=(OCCLUSION_DEPTH, WORLD_OCCLUSION),
                sample=0,
            )
        )
    return (WORLD_OCCLUSION,)
