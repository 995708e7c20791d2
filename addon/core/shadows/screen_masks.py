"""The screen-space shadow masks that shadow volumes and planar shadows write per AA sample
and the surface pass reads: one R32F target per mask light (a pixel is shadowed where the
value > 0.5) and the scene depth they are tested against."""

from ..graph.frame_graph import TargetSpec

MASK_DEPTH = "mask_depth"


def shadow_mask(slot: int) -> str:
    return f"shadow_mask[{slot}]"


def declare_masks(graph, count: int) -> tuple:
    """Declare the depth and `count` masks; returns the mask names in slot order."""
    graph.declare(MASK_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    names = tuple(shadow_mask(slot) for slot in range(count))
    for name in names:
        graph.declare(name, TargetSpec("R32F"))
    return names


def plan_mask_pass(graph, frame, node_type, name, light_count, sample) -> tuple:
    """Add `sample`'s mask pass (a node of `node_type` writing the depth and one mask per
    light) and return the masks, which that sample's surfaces read."""
    masks = declare_masks(graph, light_count)
    graph.add(
        node_type(
            name=f"{name}[{sample}]",
            writes=(MASK_DEPTH, *masks),
            sample=sample,
            offset=tuple(float(v) for v in frame.sample_offsets[sample]),
        )
    )
    return masks
