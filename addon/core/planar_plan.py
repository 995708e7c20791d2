"""Which lights, receivers and casters a frame's planar shadows use (pure NumPy)."""

from dataclasses import dataclass, field

from .planar_shadows import receiver_plane
from .shadow_volume_plan import VOLUME_LIGHTS_MAX

MASK_LIGHTS_MAX = VOLUME_LIGHTS_MAX  # one screen-space mask per light, as for volumes


@dataclass
class PlanarPlan:
    lights: list = field(default_factory=list)  # light indices, in mask order
    receivers: dict = field(default_factory=dict)  # instance index -> world plane (n, d)
    casters: list = field(default_factory=list)  # instance indices
    warnings: list = field(default_factory=list)


def plan_planar(snapshot, visible) -> PlanarPlan:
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
    plan.lights = casting[:MASK_LIGHTS_MAX]
    if len(casting) > MASK_LIGHTS_MAX:
        plan.warnings.append(f"planar shadows for at most {MASK_LIGHTS_MAX} lights")
    if not plan.casters:
        plan.lights = []
    return plan
