"""Which lights a frame shades with shadow volumes, and their volumes (thesis 7.2.2).

With `shadow_method = VOLUME`, closed casters throw exact shadow-volume shadows; an open
caster (a plane, a mesh with holes: z-fail needs closed volumes) falls back to a shadow map
of that light holding only the open casters, with a warning, and the two multiply. Volumes are
counted per AA sample into one screen-space mask per light (volume_pass.py), so at most
MASK_LIGHTS_MAX lights use them (one sampler each); further lights use maps only.
"""

from dataclasses import dataclass, field

import numpy as np

from ..graph.frame_graph import PassNode
from ..limits import MASK_LIGHTS_MAX
from .caster_alpha import caster_alpha
from .screen_masks import plan_mask_pass
from .volume_geometry import (
    edge_adjacency,
    flip_winding,
    silhouette_volume,
    transform_points,
    weld,
)

# (mesh key, content checksum) -> (vertices, tris, edges): topology does not change with
# transforms. Mesh keys hold evaluated-data pointers that a later depsgraph may reuse for other
# geometry, so the checksum of the arrays is part of the key.
_welded = {}


@dataclass
class VolumePlan:
    volumes: dict = field(default_factory=dict)  # light index -> [ShadowVolume]
    map_casters: dict = field(default_factory=dict)  # light index -> instances its map holds
    warnings: list = field(default_factory=list)


def _mesh_topology(mesh):
    key = (mesh.key, mesh.checksum)  # computed once per MeshData (cached_property)
    topology = _welded.get(key)
    if topology is None:
        vertices, tris = weld(mesh.positions, mesh.triangles)
        topology = (vertices, tris, edge_adjacency(tris))
        if len(_welded) > 256:  # meshes of earlier frames
            _welded.clear()
        _welded[key] = topology
    return topology


def _transparent(snapshot, instance) -> bool:
    return any(
        caster_alpha(snapshot, instance, slot)[0] is not None
        for slot in range(len(instance.materials))
    )


def plan_volumes(
    snapshot, is_orthographic: bool, scene_radius: float, slots: int = MASK_LIGHTS_MAX
) -> VolumePlan:
    """`slots`: screen masks the frame has (light_table.mask_slots)."""
    plan = VolumePlan()
    casters = [i for i, inst in enumerate(snapshot.instances) if inst.casts_shadow]
    if not casters:
        return plan
    # A transparent caster lets 1 - alpha through, which a volume (all or nothing) cannot:
    # it casts through the shadow map, dithered (caster_alpha.py), as an open one does.
    transparent = {i for i in casters if _transparent(snapshot, snapshot.instances[i])}
    closed = [
        i
        for i in casters
        if i not in transparent
        and _mesh_topology(snapshot.meshes[snapshot.instances[i].mesh_key])[2].closed
    ]
    open_casters = [i for i in casters if i not in set(closed)]
    # An orthographic camera cannot draw vertices at infinity: extrude far enough instead.
    distance = 4.0 * scene_radius if is_orthographic else None
    for index, light in enumerate(snapshot.lights):
        if not light.casts_shadow:
            continue
        if len(plan.volumes) >= slots or not closed:
            plan.map_casters[index] = casters
            continue
        volumes = []
        for caster in closed:
            instance = snapshot.instances[caster]
            vertices, tris, edges = _mesh_topology(snapshot.meshes[instance.mesh_key])
            if np.linalg.det(instance.matrix_world[:3, :3]) < 0.0:
                tris = flip_winding(tris)
                edges = edge_adjacency(tris)
            world = transform_points(instance.matrix_world, vertices)
            volumes.append(silhouette_volume(world, tris, edges, light, extrude_distance=distance))
        plan.volumes[index] = volumes
        if open_casters:
            plan.map_casters[index] = open_casters
    opaque_open = [i for i in open_casters if i not in transparent]
    for group, reason in (
        (opaque_open, "need closed casters"),
        (transparent, "let no light through a transparent caster"),
    ):
        if group:
            names = sorted({snapshot.instances[i].name for i in group})
            plan.warnings.append(
                f"shadow volumes {reason}; "
                f"{', '.join(names[:3])}{' …' if len(names) > 3 else ''} cast through shadow maps"
            )
    if len([i for i in plan.map_casters if i not in plan.volumes]) and closed:
        plan.warnings.append(f"shadow volumes for at most {slots} lights; the rest use shadow maps")
    return plan


# -- planning rule ----------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class VolumeMaskNode(PassNode):
    """This sample's shadow-volume count per light into the screen-space masks."""

    kind = "shadow_volume_mask"
    offset: tuple  # the sample's sub-pixel offset, in pixels


def plan_volume_masks(graph, frame, settings, sample) -> tuple:
    """The volume count of `sample`; returns the masks the sample's surfaces read."""
    volumes = frame.volumes
    if volumes is None or not volumes.volumes or not frame.draws:
        return ()
    return plan_mask_pass(
        graph, frame, VolumeMaskNode, "shadow_volumes", len(volumes.volumes), sample
    )
