"""Instancing: the frame's draws of one mesh, material slot, shader variant and winding become
one instanced draw (thesis ch. 8: fewer state changes and draw calls), their matrices in
InstanceBlocks of INSTANCES_PER_DRAW (blocks.py pack_instances). Pure NumPy planning."""

from dataclasses import replace

from .surface_plan import DrawItem


def instancing_allowed(frame, settings) -> bool:
    """Whether the frame may draw instances together: not where a pass tells objects apart
    per draw (the outlines' object ids, planar shadows' receivers, the data passes' indices,
    Cryptomatte's ids)."""
    return (
        settings.instancing
        and settings.outline is None
        and frame.planar is None
        and not settings.data_passes
        and settings.cryptomatte is None
    )


def group_instances(draws) -> list:
    """`draws` (nearest first) with the instanceable draws of one (mesh, slot, material,
    variant, winding) merged into one, placed where its nearest instance was."""
    groups, order = {}, []
    for draw in draws:
        if not draw.variant.instanceable:
            order.append([draw])
            continue
        key = (draw.mesh_key, draw.slot, draw.material_key, draw.variant, draw.flip_winding)
        if key not in groups:
            groups[key] = []
            order.append(groups[key])
        groups[key].append(draw)
    return [members[0] if len(members) == 1 else _merged(members) for members in order]


def _merged(members) -> DrawItem:
    first = members[0]
    return replace(
        first,
        variant=replace(first.variant, instanced=True),
        triangle_count=sum(m.triangle_count for m in members),
        instances=tuple(m.instance_index for m in members),
    )
