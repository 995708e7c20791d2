"""Which lights, receivers and casters a frame's planar shadows use (pure NumPy).

Planar projected shadows (Blinn 1988, thesis 7.2.1) fall onto receivers the user marks
(object.lucent.shadow_receiver): every caster is flattened onto each receiver's plane, per AA
sample, into the light's screen-space shadow mask (planar_pass.py). Only marked receivers show
these shadows, as in the thesis, where the stencil restricts them to the plane.
"""

from dataclasses import dataclass, field

import numpy as np

from ..graph.frame_graph import PassNode
from ..limits import MASK_LIGHTS_MAX
from .screen_masks import plan_mask_pass


def receiver_plane(mesh, matrix_world) -> np.ndarray | None:
    """(n, d) of a planar receiver in world space (its first triangle's plane), or None."""
    if not len(mesh.triangles):
        return None
    m = np.asarray(matrix_world, dtype=np.float64)
    corners = mesh.positions[mesh.triangles[0]].astype(np.float64) @ m[:3, :3].T + m[:3, 3]
    normal = np.cross(corners[1] - corners[0], corners[2] - corners[0])
    length = np.linalg.norm(normal)
    if length == 0.0:
        return None
    normal /= length
    return np.append(normal, -normal @ corners[0])


@dataclass
class PlanarPlan:
    lights: list = field(default_factory=list)  # light indices, in mask order
    receivers: dict = field(default_factory=dict)  # instance index -> world plane (n, d)
    casters: list = field(default_factory=list)  # instance indices
    warnings: list = field(default_factory=list)


def plan_planar(snapshot, visible, slots: int = MASK_LIGHTS_MAX) -> PlanarPlan:
    """`slots`: screen masks the frame has (light_table.mask_slots)."""
    plan = PlanarPlan()
    for index in visible:
        instance = snapshot.instances[index]
        if instance.shadow_receiver:
            plane = receiver_plane(snapshot.meshes[instance.mesh_key], instance.matrix_world)
            if plane is not None:
                plan.receivers[int(index)] = plane
    if not plan.receivers:
        plan.warnings.append("planar shadows: no object is marked as a shadow receiver")
        return plan
    plan.casters = [
        i
        for i, inst in enumerate(snapshot.instances)
        if inst.casts_shadow and not inst.shadow_receiver
    ]
    casting = [i for i, light in enumerate(snapshot.lights) if light.casts_shadow]
    plan.lights = casting[:slots]
    if len(casting) > slots:
        plan.warnings.append(f"planar shadows for at most {slots} lights")
    if not plan.casters:
        plan.lights = []
    return plan


# -- planning rule ----------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class PlanarMaskNode(PassNode):
    """This sample's planar shadows per light: receivers' depth, then every caster flattened
    onto every receiver plane into the light's mask."""

    kind = "planar_shadow_mask"
    offset: tuple


def plan_planar_masks(graph, frame, settings, sample) -> tuple:
    planar = frame.planar
    if planar is None or not planar.lights or not frame.draws:
        return ()
    return plan_mask_pass(
        graph, frame, PlanarMaskNode, "planar_shadows", len(planar.lights), sample
    )
