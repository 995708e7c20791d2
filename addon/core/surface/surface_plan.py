"""What the surface passes draw and which passes a frame's surfaces need (pure NumPy).

The draws: every visible instance's material ranges, nearest first, each with the
SurfaceVariant of its material. The nodes: the Z pass (when the view layer asks for Depth),
one surface pass per AA sample (a background pass when nothing is drawn) and one accumulate
pass per batch of up to ACCUMULATE_BATCH samples.
"""

from dataclasses import dataclass

import numpy as np

from ..graph.frame_graph import PassNode, TargetSpec
from ..limits import ACCUMULATE_BATCH
from ..scene_data import MaterialData
from ..variant import SurfaceVariant

# What an object without a material renders with (Blender's default grey, Lambert).
DEFAULT_MATERIAL = MaterialData(key="")

HOLDOUT = SurfaceVariant(holdout=True)  # a holdout's variant in a frame without light groups
SCENE_DEPTH = "scene_depth"  # the depth buffer of the surface passes
ACCUMULATION = "accumulation"
Z_PASS = "z_pass"  # camera depth at pixel centres (the Depth pass)


def material_pass_target(key: str) -> str:
    """The target of material pass `key` (core/passes.py MATERIAL_PASS_ORDER)."""
    return f"data_{key}"


def aov_target(index: int) -> str:
    """The target of the frame's shader AOV `index` (core/aovs.py)."""
    return f"data_aov[{index}]"


def sample_color(slot: int) -> str:
    return f"sample_color[{slot}]"


def group_sample(group: int, slot: int) -> str:
    """Light group `group`'s colour of one AA sample (core/light_groups.py), as sample_color."""
    return f"group_sample[{group}][{slot}]"


def group_accumulation(group: int) -> str:
    return f"group_accumulation[{group}]"


@dataclass(frozen=True)
class DrawItem:
    instance_index: int
    mesh_key: tuple
    material_key: str | None
    slot: int
    variant: SurfaceVariant
    triangle_count: int  # of all its instances
    flip_winding: bool
    # An instanced draw's instances, nearest first (instancing.py); (): instance_index alone.
    instances: tuple = ()


@dataclass(frozen=True, kw_only=True)
class CameraDepthNode(PassNode):
    """Camera depth at pixel centres (sample 0 of the AA pattern is not always the centre)."""

    kind = "camera_depth"


@dataclass(frozen=True, kw_only=True)
class SurfaceNode(PassNode):
    """One AA sample of every draw (or the background alone), into a sample colour target."""

    kind = "surface"
    slot: int  # which sample_color target
    offset: tuple  # sub-pixel offset of this sample, in pixels
    masks: tuple = ()  # the shadow masks it reads (also in reads), in sampler order


@dataclass(frozen=True, kw_only=True)
class AccumulateNode(PassNode):
    """The weighted sum of a batch of sample colours into the accumulation target."""

    kind = "accumulate"
    count: int
    weight: float
    first: bool  # the first batch overwrites the target instead of adding
    group: int = -1  # a light group's colour (group_sample, group_accumulation); -1: the frame's


def material_of(snapshot, instance, slot):
    key = instance.materials[slot] if slot < len(instance.materials) else None
    return key, snapshot.materials.get(key)


def front_to_back(indices, instances, meshes, view_matrix):
    """Nearest instances first, so the early depth test skips the shading of what they hide
    (thesis 8; measured 3-5 % of a demo frame on llvmpipe). Stable, so equal depths keep the
    scene's order and a frame is reproducible."""
    if len(indices) < 2:
        return indices
    centres = np.array(
        [
            instances[i].matrix_world
            @ np.append(0.5 * (meshes[i].bounds_min + meshes[i].bounds_max), 1.0)
            for i in indices
        ]
    )
    depth = -(centres @ np.asarray(view_matrix).T)[:, 2]
    return indices[np.argsort(depth, kind="stable")]


def plan_draws(snapshot, seen, camera, variant_for, holdout=HOLDOUT):
    """[DrawItem] of the seen instances, nearest first, then the blended ones farthest first.
    `variant_for(index, material)`: the draw's SurfaceVariant (shadows and lights included);
    `holdout`: a holdout's (its light groups' outputs too)."""
    instances = snapshot.instances
    meshes = [snapshot.meshes[i.mesh_key] for i in instances]
    draws = []
    for index in front_to_back(np.flatnonzero(seen), instances, meshes, camera.view_matrix):
        instance, mesh = instances[index], meshes[index]
        flip = bool(np.linalg.det(instance.matrix_world[:3, :3]) < 0.0)
        for slot, _first, count in mesh.material_ranges:
            material_key, material = material_of(snapshot, instance, slot)
            variant = (
                holdout
                if instance.holdout
                else variant_for(int(index), material or DEFAULT_MATERIAL)
            )
            draws.append(DrawItem(int(index), mesh.key, material_key, slot, variant, count, flip))
    # Blended surfaces after the opaque ones, farthest first, as EEVEE sorts them (per object).
    blended = [d for d in draws if d.variant.alpha == "BLENDED"]
    return [d for d in draws if d.variant.alpha != "BLENDED"] + blended[::-1]


# -- planning rules ---------------------------------------------------------------------------


def plan_camera_depth(graph, frame, settings):
    """The Z pass, when the view layer asks for Depth: one cheap depth-only pass at pixel
    centres, which the antithetic AA pattern skips for even sample counts."""
    if not settings.use_depth_pass:
        return
    graph.declare(Z_PASS, TargetSpec("R32F"))
    graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    graph.add(CameraDepthNode(name="depth", writes=(Z_PASS, SCENE_DEPTH)))
    graph.depth_output = Z_PASS


def plan_sample(graph, frame, settings, sample, reads=(), masks=(), *, shaded_once=False):
    """Sample `sample`'s surface pass, and the accumulate pass that closes its batch.
    `reads`: what this sample's surfaces read besides their masks (the shadow atlas);
    `masks`: this sample's screen-space shadow masks, in the variants' sampler order;
    `shaded_once`: the frame's one shading at pixel centres (decoupled_plan.py), which no
    accumulate pass closes."""
    batch = min(graph.samples, ACCUMULATE_BATCH)
    slot = sample % batch
    graph.declare(sample_color(slot), TargetSpec("RGBA32F"))
    graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    name = f"{'surface' if frame.draws else 'background'}[{sample}]"
    # Every sample's surfaces write the light groups beside the colour, and the first one's
    # the material passes and the shader AOVs after them, in the order of the variants'
    # fragment outputs (variant.py fragment_outputs).
    groups = () if shaded_once else tuple(range(len(frame.light_groups)))
    group_samples = tuple(group_sample(g, slot) for g in groups)
    for target in group_samples:
        graph.declare(target, TargetSpec("RGBA32F"))
    material_passes = ()
    if sample == 0:
        material_passes = tuple(material_pass_target(key) for key in frame.material_passes)
        material_passes += tuple(aov_target(k) for k in range(len(frame.aovs)))
        for target in material_passes:
            graph.declare(target, TargetSpec("RGBA32F"))
        graph.data_outputs += material_passes
    graph.add(
        SurfaceNode(
            name=name,
            reads=(*reads, *masks),
            masks=tuple(masks),
            writes=(sample_color(slot), *group_samples, *material_passes, SCENE_DEPTH),
            sample=sample,
            slot=slot,
            offset=(0.0, 0.0)
            if shaded_once
            else tuple(float(v) for v in frame.sample_offsets[sample]),
        )
    )
    if shaded_once:
        return
    if graph.samples == 1:
        graph.color_output = sample_color(0)
        graph.group_outputs = group_samples
        return
    if slot == batch - 1 or sample == graph.samples - 1:
        for group in (-1, *groups):
            _plan_accumulate(graph, sample, batch, slot, group)
        graph.color_output = ACCUMULATION
        graph.group_outputs = tuple(group_accumulation(g) for g in groups)


def _plan_accumulate(graph, sample, batch, slot, group):
    """The accumulate pass closing the batch of `sample` (at `slot` of it), of the frame's
    colour (`group` -1) or a light group's."""
    if group < 0:
        name, output = f"accumulate[{sample // batch}]", ACCUMULATION
        sources = tuple(sample_color(k) for k in range(slot + 1))
    else:
        name, output = f"accumulate_group[{group}][{sample // batch}]", group_accumulation(group)
        sources = tuple(group_sample(group, k) for k in range(slot + 1))
    graph.declare(output, TargetSpec("RGBA32F"))
    graph.add(
        AccumulateNode(
            name=name,
            # Later batches add to what the earlier ones accumulated.
            reads=sources + (() if sample < batch else (output,)),
            writes=(output,),
            sample=sample,
            count=slot + 1,
            weight=1.0 / graph.samples,
            first=sample < batch,
            group=group,
        )
    )
