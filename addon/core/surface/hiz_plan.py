"""Occlusion culling's planning rule (core/occlusion_culling.py): where the frame plans an
OcclusionPlan, per AA sample the occluders' depth at that sample's jitter reduced into the
Hi-Z level (ping-ponging between two small targets), then a node that reads the level back
and decides which draws the surface passes leave out. All before the first sample's
surfaces."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec

HIZ_DEPTH = "hiz_occluder_depth"  # the occluders' depth at one sample's jitter


def hiz_level(level_set: int) -> str:
    return f"hiz_level[{level_set}]"


@dataclass(frozen=True, kw_only=True)
class HiZSampleNode(PassNode):
    """The occluders' depth at one AA sample's jitter, folded into the Hi-Z level."""

    kind = "hiz_sample"
    offset: tuple  # the sample's sub-pixel offset, in pixels
    level_in: int  # the set holding the earlier samples' level (-1: the first sample)
    level_out: int


@dataclass(frozen=True, kw_only=True)
class HiZCullNode(PassNode):
    """Reads the Hi-Z level back and marks the draws it hides (FrameContext.occluded)."""

    kind = "hiz_cull"
    level: int  # the set holding every sample's level


def plan_occlusion_culling(graph, frame, settings):
    plan = frame.occlusion
    if plan is None:
        return
    graph.declare(HIZ_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    samples = len(frame.sample_offsets)
    for sample, offset in enumerate(frame.sample_offsets):
        level_out = sample % 2
        level_in = -1 if sample == 0 else 1 - level_out
        graph.declare(hiz_level(level_out), TargetSpec("R32F", size=plan.hiz_size))
        graph.add(
            HiZSampleNode(
                name=f"hiz[{sample}]",
                reads=() if level_in < 0 else (hiz_level(level_in),),
                writes=(HIZ_DEPTH, hiz_level(level_out)),
                offset=tuple(float(v) for v in offset),
                level_in=level_in,
                level_out=level_out,
            )
        )
    last = (samples - 1) % 2
    graph.add(HiZCullNode(name="hiz_cull", reads=(hiz_level(last),), level=last))
