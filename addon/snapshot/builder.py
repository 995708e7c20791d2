"""Walks depsgraph.object_instances once and fills a SceneSnapshot."""

import math

import numpy as np

from ..core.aovs import requested_aovs
from ..core.cryptomatte import requested_cryptomatte
from ..core.light_groups import requested_light_groups
from ..core.limits import MAX_LIGHTS
from ..core.passes import DATA_PASS_KEYS, MIST_FALLOFF, MistOptions, requested_passes
from ..core.post.post_options import (
    read_bloom,
    read_dof_gather,
    read_exposure,
    read_outline,
)
from ..core.scene_data import InstanceData, RenderSettings, SceneSnapshot
from .image_cache import read_lut
from .lights import extract_light
from .materials import extract_material
from .meshes import extract_mesh
from .world import extract_world
from .world_look import look_world

MESH_LIKE = {"MESH", "CURVE", "SURFACE", "FONT", "META"}


def render_settings(scene, view_layer, *, viewport=False) -> RenderSettings:
    props = scene.lucent
    return RenderSettings(
        aa_samples=props.viewport_aa_samples if viewport else props.aa_samples,
        filter_size=scene.render.filter_size,
        film_transparent=scene.render.film_transparent,
        use_depth_pass=bool(view_layer.use_pass_z) and not viewport,
        shadow_method=props.shadow_method,
        shadow_filter=props.shadow_filter,
        shadow_evaluation=props.shadow_evaluation,
        shadow_map_size=int(props.shadow_map_size),
        shadow_resolution=props.shadow_resolution,
        shadow_kernel_radius=float(props.shadow_kernel_radius),
        shadow_bias_constant=props.shadow_bias_constant,
        shadow_bias_slope=props.shadow_bias_slope,
        shadow_normal_offset=props.shadow_normal_offset,
        texture_budget_mb=int(props.texture_budget_mb),
        world_occlusion=bool(props.world_occlusion),
        world_occlusion_method=props.world_occlusion_method,
        world_suns=int(props.world_suns),
        light_size_samples=int(props.light_size_samples),
        light_threshold=float(getattr(scene.eevee, "light_threshold", 0.01)),
        light_culling=props.light_culling,
        instancing=bool(props.use_instancing),
        occlusion_culling=bool(props.use_occlusion_culling),
        aa_shading=str(props.aa_shading),
        world_lobe_samples=int(props.world_lobe_samples),
        bloom=read_bloom(props),
        auto_exposure=read_exposure(props),
        **_grade(props),
        outline=read_outline(props),
        dof_gather=read_dof_gather(props),
        trail_alpha=_trail_alpha(scene) if viewport else 0.0,
        **({} if viewport else _data_passes(scene, view_layer)),
    )


def _data_passes(scene, view_layer) -> dict:
    """The data passes the view layer asks for, the world's mist settings for Mist,
    Cryptomatte's kinds and depth, the shader AOVs and the light groups."""
    keys = tuple(k for k in requested_passes(view_layer) if k in DATA_PASS_KEYS)
    passes = {
        "cryptomatte": requested_cryptomatte(view_layer),
        "aovs": requested_aovs(view_layer),
        "light_groups": requested_light_groups(view_layer),
    }
    if not keys:
        return passes
    mist = None
    if "mist" in keys:
        settings = scene.world.mist_settings if scene.world is not None else None
        mist = MistOptions(
            start=float(settings.start) if settings else 5.0,
            depth=float(settings.depth) if settings else 25.0,
            falloff=MIST_FALLOFF.get(settings.falloff if settings else "QUADRATIC", 2.0),
        )
    return {"data_passes": keys, "mist": mist, **passes}


def _grade(props) -> dict:
    """The colour grade's settings; a LUT grade without a usable image grades nothing (the
    panel and the render say why: final_render.py)."""
    if props.color_grade != "LUT":
        return {"color_grade": props.color_grade}
    lut = read_lut(props.color_grade_lut)
    return {"color_grade": "LUT", "color_lut": lut} if lut is not None else {}


def _trail_alpha(scene) -> float:
    """The viewport's motion trail per redraw at the scene's frame rate (trail_pass.py)."""
    from ..core.motion_blur import frames_per_second
    from ..core.post.trail_pass import trail_alpha

    if not scene.lucent.motion_trail:
        return 0.0
    return trail_alpha(float(scene.lucent.motion_trail_time), frames_per_second(scene.render))


def motion_key(inst) -> tuple:
    """An object instance's identity across depsgraph evaluations (another time of the
    shutter): its object's name and, for instances made by another object, their persistent
    id."""
    persistent = tuple(inst.persistent_id) if inst.is_instance else ()
    return (inst.object.original.name, persistent)


def instance_matrices(depsgraph) -> dict:
    """{motion_key: world matrix} of the depsgraph's mesh instances: what motion blur by
    reconstruction reads at the shutter's opening and closing (no mesh is extracted)."""
    return {
        motion_key(inst): np.array(inst.matrix_world, dtype=np.float64)
        for inst in depsgraph.object_instances
        if inst.object.type in ("MESH", "CURVE", "SURFACE", "META", "FONT")
    }


def _holdout(obj, view_layer) -> bool:
    """The object's own Holdout, or its collection's in `view_layer`."""
    return bool(getattr(obj, "is_holdout", False)) or _collection_flag(
        obj, "holdout_get", view_layer
    )


def _indirect_only(obj, view_layer) -> bool:
    """In an Indirect Only collection of `view_layer`: Cycles keeps such objects out of camera
    rays and in every other ray, so here they cast shadows without being drawn."""
    return _collection_flag(obj, "indirect_only_get", view_layer)


def _collection_flag(obj, getter: str, view_layer) -> bool:
    """A flag of the object's collections in `view_layer` (Object.holdout_get,
    indirect_only_get), asked of the original object and view layer: they read its layer
    collections, which the evaluated ones do not answer for."""
    try:
        return bool(getattr(obj.original, getter)(view_layer=view_layer))
    except (AttributeError, TypeError, RuntimeError):
        return False


def _asset_name(obj) -> str:
    """Cryptomatte's asset of `obj`: its topmost parent's name, or its own (Blender's
    BKE_cryptomatte_asset_hash)."""
    while obj.parent is not None:
        obj = obj.parent
    return obj.name


def _planar_receiver(obj) -> bool:
    settings = getattr(obj.original, "lucent", None)
    return bool(settings is not None and settings.shadow_receiver)


class SnapshotBuilder:
    """Builds snapshots; keeps extracted meshes by key until their object's geometry changes."""

    def __init__(self):
        self._meshes = {}
        self._geometry_version = {}

    def geometry_changed(self, object_name: str):
        self._geometry_version[object_name] = self._geometry_version.get(object_name, 0) + 1

    def build(self, depsgraph) -> SceneSnapshot:
        snap = SceneSnapshot()
        materials = {}
        mesh_uv_maps = {}
        used_keys = set()
        aovs = requested_aovs(depsgraph.view_layer)
        for inst in depsgraph.object_instances:
            obj = inst.object
            if obj.type == "LIGHT":
                light = extract_light(obj.data, inst.matrix_world, obj.name)
                if light is not None:
                    light.light_group = str(getattr(obj, "lightgroup", ""))
                    snap.lights.append(light)
                if (
                    obj.data.type == "AREA"
                    and getattr(obj.data, "spread", math.pi) < math.pi - 1e-4
                ):
                    snap.warnings.append(f"{obj.name}: an area light's Spread is read as 180 deg")
                continue
            if obj.type not in MESH_LIKE or not inst.show_self:
                continue
            slot_materials = []
            for slot in obj.material_slots:
                material = slot.material
                if material is None:
                    slot_materials.append(None)
                    continue
                if material.name_full not in materials:
                    materials[material.name_full] = extract_material(
                        material, snap.textures, snap.warnings, aovs
                    )
                slot_materials.append(material.name_full)
            used = [materials[m] for m in slot_materials if m]
            uv_maps = {m.uv_map for m in used} - {None}
            needs = (
                next(iter(uv_maps), None),
                any(m.needs_tangents for m in used),
                any(m.needs_face_normals for m in used),
                next((m.color_attribute for m in used if m.color_attribute is not None), None),
                any(m.needs_generated for m in used),
                next((m.extra_uv_maps for m in used if m.extra_uv_maps), ()),
            )
            # What the materials need from the mesh is part of its key: a material switched
            # to flat shading gets a mesh (and GPU buffers) with face normals.
            key = (*self._mesh_key(inst, obj), needs)
            if key not in snap.meshes:
                mesh = self._extract(obj, key, needs)
                if mesh is None:
                    continue
                snap.meshes[key] = mesh
                mesh_uv_maps[key] = uv_maps
            used_keys.add(key)
            lod = () if _emitted(inst, obj) else self._level_of_detail(obj, needs)
            if lod and lod[0] not in snap.meshes:
                lod_mesh = self._extract_data(lod[0], obj.original.lucent.lod_mesh, needs)
                if lod_mesh is None:
                    lod = ()
                else:
                    snap.meshes[lod[0]] = lod_mesh
            if lod:
                used_keys.add(lod[0])
            if len(mesh_uv_maps[key]) > 1:
                snap.warnings.append(f"{obj.name}: materials use several UV maps; using one")
            if len({m.extra_uv_maps for m in used if m.extra_uv_maps}) > 1:
                snap.warnings.append(
                    f"{obj.name}: its materials name different other UV maps; using the first's"
                )
            snap.instances.append(
                InstanceData(
                    mesh_key=key,
                    matrix_world=np.array(inst.matrix_world, dtype=np.float64),
                    materials=tuple(slot_materials),
                    holdout=_holdout(obj, depsgraph.view_layer),
                    name=obj.name,
                    motion_key=motion_key(inst),
                    casts_shadow=bool(getattr(obj, "visible_shadow", True)),
                    visible_camera=bool(getattr(obj, "visible_camera", True))
                    and not _indirect_only(obj, depsgraph.view_layer),
                    shadow_receiver=_planar_receiver(obj),
                    pass_index=int(getattr(obj, "pass_index", 0)),
                    asset_name=_asset_name(obj),
                    light_group=str(getattr(obj, "lightgroup", "")),
                    lod=lod,
                )
            )
        for key in set(self._meshes) - used_keys:
            del self._meshes[key]
        if len(snap.lights) > MAX_LIGHTS:
            snap.warnings.append(
                f"{len(snap.lights)} lights: the first {MAX_LIGHTS} light the frame, the rest "
                "are left out"
            )
            del snap.lights[MAX_LIGHTS:]
        snap.materials = materials
        scene = depsgraph.scene
        snap.world = look_world(scene.lucent, snap.textures, snap.warnings) or extract_world(
            scene.world, snap.textures, snap.warnings
        )
        # The look's HDRI stands in for the scene's world, in its light group.
        snap.world.light_group = str(getattr(scene.world, "lightgroup", ""))
        settings = getattr(scene.world, "light_settings", None)
        if settings is not None:
            snap.world.occlusion_distance = float(settings.distance)
        return snap

    def _mesh_key(self, inst, obj) -> tuple:
        name = obj.original.name_full
        version = self._geometry_version.get(name, 0)
        if obj.type == "MESH":
            # The evaluated mesh is shared by every instance of it in this depsgraph; the
            # version moves on when the viewport reports a geometry change, so a pointer that
            # Blender reuses for new geometry never hits a stale entry.
            return ("mesh", obj.data.as_pointer(), name, version)
        owner = inst.parent.original.name_full if inst.is_instance and inst.parent else ""
        return ("object", name, owner, inst.random_id, version)

    def _level_of_detail(self, obj, needs) -> tuple:
        """(the lower-detail mesh's key, its screen size) where the object names one that
        is not its own mesh (Object > Lucent Level of Detail), else ()."""
        settings = getattr(obj.original, "lucent", None)
        lod_mesh = getattr(settings, "lod_mesh", None)
        if lod_mesh is None or obj.type != "MESH" or lod_mesh == obj.original.data:
            return ()
        # The viewport reports an edit of the mesh by its name (geometry_changed).
        version = self._geometry_version.get(lod_mesh.name_full, 0)
        lod_key = ("lod", lod_mesh.as_pointer(), lod_mesh.name_full, version, needs)
        return (lod_key, float(settings.lod_screen_size))

    def _extract_data(self, key, mesh_data, needs):
        """A mesh datablock itself (a level of detail: no object, no modifiers). It is the
        user's own mesh, not an evaluated copy: the tangents a normal map asks for are freed
        after, as they were."""
        cached = self._meshes.get(key)
        if cached is None:
            had_tangents = _has_tangents(mesh_data)
            try:
                cached = extract_mesh(mesh_data, key, **_mesh_options(*needs))
            finally:
                if needs[1] and not had_tangents:
                    mesh_data.free_tangents()
            self._meshes[key] = cached
        return cached if cached.triangle_count else None

    def _extract(self, obj, key, needs):
        cached = self._meshes.get(key)
        if cached is not None:
            return cached
        options = _mesh_options(*needs)
        if obj.type == "MESH":
            mesh = extract_mesh(obj.data, key, **options)
        else:
            temp = obj.to_mesh()
            if temp is None:
                return None
            try:
                mesh = extract_mesh(temp, key, **options)
            finally:
                obj.to_mesh_clear()
        if mesh.triangle_count == 0:
            return None
        self._meshes[key] = mesh
        return mesh


def _mesh_options(
    uv_map, needs_tangents, needs_face_normals, color_attribute, generated, extra_uv_maps
) -> dict:
    """extract_mesh's options from what the materials need of a mesh (its key's last part)."""
    return {
        "uv_map": uv_map,
        "need_tangents": needs_tangents,
        "need_face_normals": needs_face_normals,
        "color_attribute": color_attribute,
        "need_generated": generated,
        "extra_uv_maps": extra_uv_maps,
    }


def _emitted(inst, obj) -> bool:
    """Geometry an object's own geometry nodes make (instances of a mesh, not of an object):
    the object's level of detail is its own mesh's, not theirs."""
    return bool(inst.is_instance and inst.parent and inst.parent.original == obj.original)


def _has_tangents(mesh) -> bool:
    """Whether `mesh` holds computed tangents already (a zero tangent: none)."""
    if not len(mesh.loops):
        return False
    return any(abs(v) > 0.0 for v in mesh.loops[0].tangent)
