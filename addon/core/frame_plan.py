"""Which passes a frame needs, decided from the snapshot and settings before any GPU work.

This is the one place where "skip what the scene does not need" is decided; the renderer
runs exactly the passes listed and the stats report this plan.
"""

from dataclasses import dataclass, field

import numpy as np

from .culling import visible_mask
from .planar_plan import PlanarPlan, plan_planar
from .scene_data import MaterialData
from .shadow_layout import MAX_SHADOW_LAYERS, ShadowLayout, plan_shadows, world_boxes
from .shadow_volume_plan import VolumePlan, plan_volumes

# What an object without a material renders with (Blender's default grey, Lambert).
DEFAULT_MATERIAL = MaterialData(key="")

# AA samples summed by one accumulate pass (at most 8 samplers in accumulate_frag.glsl).
ACCUMULATE_BATCH = 8


@dataclass
class DrawItem:
    instance_index: int
    mesh_key: tuple
    material_key: str | None
    slot: int
    variant: tuple  # shader defines
    triangle_count: int
    flip_winding: bool


@dataclass
class FramePlan:
    width: int
    height: int
    samples: int
    passes: list = field(default_factory=list)  # ordered pass names
    draws: list = field(default_factory=list)  # [DrawItem] for each geometry pass
    culled_count: int = 0
    triangle_count: int = 0
    shadows: ShadowLayout = None
    volumes: VolumePlan = None  # shadow_method VOLUME only
    planar: PlanarPlan = None  # shadow_method PLANAR only
    warnings: list = field(default_factory=list)

    @property
    def mask_lights(self) -> list:
        """Lights shadowed through screen-space masks (volumes or planar), in mask order."""
        if self.volumes is not None:
            return sorted(self.volumes.volumes)
        if self.planar is not None:
            return list(self.planar.lights)
        return []


def _variant_for(instance, material) -> tuple:
    """The shader defines of a draw: exactly the models and inputs its material uses."""
    if instance.holdout:
        return ("LUCENT_HOLDOUT",)
    m = material if material is not None else DEFAULT_MATERIAL
    defines = [f"LUCENT_DIFFUSE_{m.diffuse_model}", f"LUCENT_SHADING_{m.shading_method}"]
    if m.specular_model != "NONE":
        defines.append(f"LUCENT_SPECULAR_{m.specular_model}")
        if m.specular_model == "WARD_ANISO" and not m.ward_exact:
            defines.append("LUCENT_WARD_FAST")
        if m.energy_normalized and m.specular_model in ("PHONG", "BLINN_PHONG"):
            defines.append("LUCENT_ENERGY_NORMALIZED")
        per_pixel = m.shading_method in ("PER_PIXEL", "HYBRID")
        if m.specular_model == "BLINN_PHONG" and m.per_vertex_half_vector and per_pixel:
            defines.append("LUCENT_VERTEX_HALF_VECTOR")
    if m.base_texture is not None:
        defines.append("LUCENT_BASE_TEXTURE")
    return tuple(sorted(defines))


def _with_shadows(variant, shadow_defines):
    if not shadow_defines or "LUCENT_HOLDOUT" in variant:
        return variant
    return tuple(sorted((*variant, *shadow_defines)))


def _front_to_back(indices, instances, meshes, view_matrix):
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


def plan_frame(snapshot, camera, settings, width=None, height=None) -> FramePlan:
    width = width or camera.width
    height = height or camera.height
    plan = FramePlan(width=width, height=height, samples=max(1, int(settings.aa_samples)))

    instances = snapshot.instances
    view_projection = camera.projection_matrix @ camera.view_matrix
    if instances:
        meshes = [snapshot.meshes[i.mesh_key] for i in instances]
        visible = visible_mask(
            np.array([m.bounds_min for m in meshes]),
            np.array([m.bounds_max for m in meshes]),
            np.array([i.matrix_world for i in instances]),
            view_projection,
        )
    else:
        meshes, visible = [], np.zeros(0, dtype=bool)
    plan.culled_count = int((~visible).sum())
    seen = np.array([i.visible_camera for i in instances], dtype=bool) & visible
    casters_for = None
    if settings.shadow_method == "VOLUME" and instances:
        boxes = world_boxes(snapshot, range(len(instances))).reshape(-1, 3)
        radius = float(np.linalg.norm(boxes.max(axis=0) - boxes.min(axis=0))) + 1.0
        plan.volumes = plan_volumes(snapshot, camera.is_orthographic, radius)
        plan.warnings.extend(plan.volumes.warnings)
        casters_for = plan.volumes.map_casters
    if settings.shadow_method == "PLANAR":
        plan.planar = plan_planar(snapshot, np.flatnonzero(seen))
        plan.warnings.extend(plan.planar.warnings)
        casters_for = {}  # planar shadows replace the maps
    plan.shadows = plan_shadows(
        snapshot,
        view_projection,
        np.flatnonzero(seen),
        settings.shadow_map_size,
        casters_for,
        camera.view_matrix,
    )
    if plan.shadows.dropped:
        plan.warnings.append(
            f"the shadow atlas holds {MAX_SHADOW_LAYERS} maps; these lights cast no shadows: "
            + ", ".join(plan.shadows.dropped)
        )
    shadow_defines = ()
    if plan.shadows.layers:
        shadow_defines = ("LUCENT_SHADOWS", f"LUCENT_SHADOW_FILTER_{settings.shadow_filter}")
        if settings.shadow_filter == "PCF":
            radius = int(settings.shadow_kernel_radius)
            shadow_defines += (f"LUCENT_SHADOW_PCF_RADIUS={radius}",)
    mask_lights = plan.mask_lights
    if mask_lights:
        # Which light each screen-space shadow mask belongs to, as compile-time constants.
        shadow_defines += ("LUCENT_SHADOW_MASKS",) + tuple(
            f"LUCENT_MASK_LIGHT_{slot}={light}" for slot, light in enumerate(mask_lights)
        )

    for index in _front_to_back(np.flatnonzero(seen), instances, meshes, camera.view_matrix):
        instance, mesh = instances[index], meshes[index]
        flip = bool(np.linalg.det(instance.matrix_world[:3, :3]) < 0.0)
        for slot, _first, count in mesh.material_ranges:
            material_key = instance.materials[slot] if slot < len(instance.materials) else None
            material = snapshot.materials.get(material_key)
            plan.draws.append(
                DrawItem(
                    int(index),
                    mesh.key,
                    material_key,
                    slot,
                    _with_shadows(
                        _variant_for(instance, material),
                        shadow_defines
                        if plan.planar is None or index in plan.planar.receivers
                        else (),
                    ),
                    count,
                    flip,
                )
            )
            plan.triangle_count += count

    if not plan.draws:
        # Nothing to draw: every AA sample would be the same flat background.
        plan.samples = 1
        plan.passes.append("background[0]")
        return plan
    plan.passes[:0] = [f"shadow[{i}]" for i in range(len(plan.shadows.layers))]
    if mask_lights:
        kind = "shadow_volumes" if plan.volumes is not None else "planar_shadows"
        for s in range(plan.samples):
            plan.passes.append(f"{kind}[{s}]")
    if settings.use_depth_pass:
        # The Z pass is sampled at pixel centres, which the antithetic AA pattern skips for
        # even counts: one cheap depth-only pass (the holdout shader) when Z is asked for.
        plan.passes.append("depth")
    batch = min(plan.samples, ACCUMULATE_BATCH)
    for s in range(plan.samples):
        plan.passes.append(f"surface[{s}]")
        if plan.samples > 1 and (s % batch == batch - 1 or s == plan.samples - 1):
            plan.passes.append(f"accumulate[{s // batch}]")
    return plan


def describe(plan: FramePlan) -> str:
    counts = {}
    for name in plan.passes:
        kind = name.split("[")[0]
        counts[kind] = counts.get(kind, 0) + 1
    return (
        f"{plan.width}x{plan.height} {plan.samples} AA | "
        + " + ".join(f"{kind}×{n}" for kind, n in counts.items())
        + f" | {len(plan.draws)} draws, {plan.triangle_count} tris, {plan.culled_count} culled"
    )
