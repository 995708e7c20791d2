"""The frame's draws resolved to GPU objects once per frame (not per sample), and drawing them.

Every pass that draws the scene's surfaces (the Z pass, the AA samples, the depth under
shadow volumes and planar shadows) draws these, with its own variant where it needs only depth.
"""

from dataclasses import dataclass, replace

import gpu
import numpy as np

from ..blocks import gl_matrix, pack_instances, pack_material
from ..cryptomatte import draw_ids
from ..limits import INSTANCES_PER_DRAW
from ..shadows.visibility_plan import SHADOW_VISIBILITY
from ..variant import DATA_BUFFER, DEPTH_ONLY, SurfaceVariant, mask_sampler
from ..world.world_nodes import WORLD_IRRADIANCE, WORLD_SPECULAR
from .material_codegen import texture_sampler
from .surface_plan import DEFAULT_MATERIAL
from .surface_shader import surface_info


@dataclass(frozen=True)
class PreparedDraw:
    shader: object
    variant: SurfaceVariant
    batch: object
    model: list
    normal: list
    material_ubo: object = None  # None: a holdout (no lighting, no material)
    second_material_ubo: object = None  # a mixed shader's second BSDF (material_b_block)
    textures: tuple = ()  # the material graphs' images, by slot
    normal_texture: object = None
    coat_normal_texture: object = None
    ggx_tables: tuple = ()  # (ggx_E, gen_schlick_ior_s) textures, for a roughness graph
    flip_winding: bool = False
    instance_index: int = -1
    backface_culling: bool = False
    # A blended surface without Transparency Overlap: its depth first (this DEPTH_ONLY shader,
    # no colour), so only its front layer blends (EEVEE's prepass).
    prepass_shader: object = None
    # An instanced draw's instances and InstanceBlocks ((ubo, instances in it), ...); model
    # and normal are then unused.
    instances: tuple = ()
    instance_blocks: tuple = ()
    pass_indices: tuple = (0.0, 0.0)  # the object's and the material's Pass Index
    crypto_ids: tuple = (0.0, 0.0, 0.0)  # Cryptomatte's object, material and asset ids


def _normal_matrices(models) -> np.ndarray:
    """(k, 3, 3) inverse transposes of the models' 3 x 3 parts; zero for a zero-scale object
    (safe_normalize then gives 0)."""
    linear = np.asarray(models, np.float64)[:, :3, :3]
    singular = np.abs(np.linalg.det(linear)) < 1e-300
    safe = np.where(singular[:, None, None], np.eye(3), linear)
    normals = np.transpose(np.linalg.inv(safe), (0, 2, 1))
    normals[singular] = 0.0
    return normals


def instance_blocks(models, normals) -> tuple:
    """((InstanceBlock ubo, instances in it), ...): `models` (k, 4, 4) and their normal
    matrices (k, 3, 3), INSTANCES_PER_DRAW a block. Keep them until their draws are done: a
    freed block reads as zeros."""
    blocks = []
    for first in range(0, len(models), INSTANCES_PER_DRAW):
        part = slice(first, first + INSTANCES_PER_DRAW)
        ubo = gpu.types.GPUUniformBuf(pack_instances(models[part], normals[part]))
        blocks.append((ubo, len(models[part])))
    return tuple(blocks)


def instance_blocks_of(snapshot, instances) -> tuple:
    """The InstanceBlocks of an instanced draw's instances."""
    return instance_blocks_for(np.array([snapshot.instances[i].matrix_world for i in instances]))


def instance_blocks_for(models) -> tuple:
    """The InstanceBlocks of instances with these world matrices (k, 4, 4)."""
    return instance_blocks(models, _normal_matrices(models))


def _material_ubo(material_ubos, material):
    """The material block of `material`, packed once a frame per material."""
    if material.key not in material_ubos:
        material_ubos[material.key] = gpu.types.GPUUniformBuf(pack_material(material))
    return material_ubos[material.key]


def surface_shader(renderer, variant: SurfaceVariant):
    return renderer.shaders.get(variant, lambda: surface_info(variant))


def prepare_draws(renderer, snapshot, draw_items) -> list:
    prepared = []
    gpu_meshes, material_ubos = {}, {}
    for item in draw_items:
        mesh = snapshot.meshes[item.mesh_key]
        if item.mesh_key not in gpu_meshes:
            gpu_meshes[item.mesh_key] = renderer.meshes.get(mesh)
        batch = next(b for slot, b, _n in gpu_meshes[item.mesh_key].batches if slot == item.slot)
        instance = snapshot.instances[item.instance_index]
        material = snapshot.materials.get(item.material_key) or DEFAULT_MATERIAL
        variant = item.variant
        normal_texture = None
        textures = tuple(
            renderer.textures.get(snapshot.textures[key])
            for key in material.texture_slots[: variant.texture_count]
        )
        if variant.normal_map:
            normal_texture = renderer.textures.get(snapshot.textures[material.normal_texture])
        coat_normal_texture = None
        if variant.coat_normal == "MAP" and not variant.holdout:
            coat_normal_texture = renderer.textures.get(
                snapshot.textures[material.coat_normal_texture]
            )
        ubo = second_ubo = None
        if not variant.holdout:
            ubo = _material_ubo(material_ubos, material)
            if variant.second is not None:
                second_ubo = _material_ubo(material_ubos, material.second)
        model = instance.matrix_world
        normal_matrix = _normal_matrices([model])[0]
        prepared.append(
            PreparedDraw(
                shader=surface_shader(renderer, variant),
                variant=variant,
                batch=batch,
                model=gl_matrix(model).tolist(),
                normal=gl_matrix(normal_matrix).tolist(),
                material_ubo=ubo,
                second_material_ubo=second_ubo,
                textures=textures,
                normal_texture=normal_texture,
                coat_normal_texture=coat_normal_texture,
                ggx_tables=renderer.ggx_tables() if variant.per_pixel_tables else (),
                flip_winding=item.flip_winding,
                instance_index=item.instance_index,
                backface_culling=material.backface_culling,
                prepass_shader=surface_shader(renderer, DEPTH_ONLY)
                if variant.alpha == "BLENDED" and not material.transparency_overlap
                else None,
                instances=item.instances,
                instance_blocks=instance_blocks_of(snapshot, item.instances)
                if item.instances
                else (),
                pass_indices=(float(instance.pass_index), float(material.pass_index)),
                crypto_ids=draw_ids(instance, material),
            )
        )
    return prepared


def data_draws(renderer, draws) -> list:
    """The data passes' draws (data_pass.py): a per-pixel surface with a normal map or a bump
    with its own material and a data variant that writes the shading normal (Cycles' Normal
    pass follows them), every other one with DATA_BUFFER, as depth_only gives it."""
    out = []
    for d in draws:
        v = d.variant
        bent = v.normal_map or v.bump_graph is not None
        if bent and not v.holdout and v.method.per_pixel_normal and v.alpha != "BLENDED":
            # Unshadowed, no screen-space masks: drawn before any sample's (the colour it also
            # shades goes to no target).
            own = replace(
                v,
                data_buffer=True,
                material_passes=(),
                aovs=(),
                light_groups=None,
                shadow_filter=None,
                pcf_radius=0,
                mask_lights=(),
                world_occlusion=-1,
            )
            out.append(replace(d, shader=surface_shader(renderer, own), variant=own))
        else:
            out.extend(depth_only(renderer, [d], DATA_BUFFER))
    return out


def depth_only(renderer, draws, variant: SurfaceVariant, *, blended_hashed=False) -> list:
    """The draws that write depth, with a depth-writing holdout variant (DEPTH_ONLY or
    CAMERA_DEPTH; a hashed alpha keeps its graph and images, SurfaceVariant.for_depth;
    `blended_hashed`: a blended one is dithered too)."""
    out = []
    for d in draws:
        own = d.variant.for_depth(variant, blended_hashed=blended_hashed)
        if own is None:
            continue
        if d.instance_blocks:
            own = replace(own, instanced=True)
        out.append(
            replace(
                d,
                shader=surface_shader(renderer, own),
                variant=own,
                material_ubo=None,
                textures=d.textures if own.alpha_graph is not None else (),
                normal_texture=None,
                coat_normal_texture=None,
                ggx_tables=(),
                prepass_shader=None,
            )
        )
    return out


def _bind_world(ctx, shader, variant):
    """The world-light maps of a world-lit variant, and the metal albedo table where it reads
    it (the world's glossy light, the Glossy Color pass)."""
    if variant.metal_albedo_table:
        shader.uniform_sampler("principled_metal_st", ctx.renderer.metal_albedo_table())
    if variant.holdout or variant.world != "MAP":
        return
    shader.uniform_sampler("world_irradiance_map", ctx.texture(WORLD_IRRADIANCE))
    shader.uniform_sampler("world_specular", ctx.texture(WORLD_SPECULAR))


def draw_surfaces(ctx, draws, frame_ubo, *, shadows=None, masks=()):
    """Draw `draws` with depth test and writes. `shadows`: (ShadowBlock ubo, atlas) for
    variants that read shadow maps; `masks`: the screen-space shadow masks, in slot order, and
    the world light's visibility after them where the frame occludes it."""
    gpu.state.depth_test_set("LESS_EQUAL")
    gpu.state.depth_mask_set(True)
    current = None
    try:
        # Uniforms a variant compiles out (a holdout has no lights) must not be set.
        for draw in draws:
            shader, variant = draw.shader, draw.variant
            gpu.state.front_facing_set(draw.flip_winding)
            gpu.state.face_culling_set("BACK" if draw.backface_culling else "NONE")
            if draw.prepass_shader is not None:
                _depth_prepass(ctx, draw, frame_ubo)
                current = None
            if shader is not current:
                shader.bind()
                shader.uniform_block("frame_block", frame_ubo)
                if not variant.holdout:
                    shader.uniform_block("light_block", ctx.light_ubo)
                if variant.shadowed:
                    shader.uniform_block("shadow_block", shadows[0])
                    shader.uniform_sampler("shadow_atlas", shadows[1])
                elif variant.shadow_once and not variant.holdout:
                    shader.uniform_sampler("shadow_visibility", ctx.texture(SHADOW_VISIBILITY))
                for slot in range(len(variant.mask_lights)):
                    shader.uniform_sampler(mask_sampler(slot), masks[slot])
                if variant.world_occlusion >= 0:  # after the frame's shadow masks
                    shader.uniform_sampler("world_occlusion", masks[variant.world_occlusion])
                if variant.light_table:
                    shader.uniform_sampler("light_table", ctx.light_table)
                _bind_world(ctx, shader, variant)
                current = shader
            if not variant.instanced:
                shader.uniform_float("model_matrix", draw.model)
            if variant.geometry_buffer:
                shader.uniform_float("normal_matrix", draw.normal)
                shader.uniform_int("object_id", draw.instance_index)
            if variant.data_buffer:
                shader.uniform_float("normal_matrix", draw.normal)
                shader.uniform_float("pass_indices", draw.pass_indices)
            if variant.crypto_buffer:
                shader.uniform_float("crypto_ids", draw.crypto_ids)
            if draw.material_ubo is not None:
                if not variant.instanced:
                    shader.uniform_float("normal_matrix", draw.normal)
                shader.uniform_block("material_block", draw.material_ubo)
                if draw.second_material_ubo is not None:
                    shader.uniform_block("material_b_block", draw.second_material_ubo)
            for slot, texture in enumerate(draw.textures):
                shader.uniform_sampler(texture_sampler(slot), texture)
            if draw.ggx_tables:
                shader.uniform_sampler("principled_ggx_e", draw.ggx_tables[0])
                shader.uniform_sampler("principled_s_ior", draw.ggx_tables[1])
            if draw.normal_texture is not None:
                shader.uniform_sampler("normal_texture", draw.normal_texture)
            if draw.coat_normal_texture is not None:
                shader.uniform_sampler("coat_normal_texture", draw.coat_normal_texture)
            if variant.alpha == "HASHED":
                shader.uniform_int("alpha_seed", draw.instance_index)
            blended = variant.alpha == "BLENDED"
            gpu.state.blend_set("ALPHA" if blended else "NONE")
            gpu.state.depth_mask_set(not blended)
            if variant.instanced:
                for block, count in draw.instance_blocks:
                    shader.uniform_block("instance_block", block)
                    draw.batch.draw_instanced(shader, instance_start=0, instance_count=count)
                    ctx.draw_calls += 1
            else:
                draw.batch.draw(shader)
                ctx.draw_calls += 1
    finally:
        gpu.state.front_facing_set(False)
        gpu.state.face_culling_set("NONE")
        gpu.state.blend_set("NONE")
        gpu.state.depth_test_set("NONE")
        gpu.state.depth_mask_set(False)


def _depth_prepass(ctx, draw, frame_ubo):
    """The depth of a blended draw, no colour: its own layers behind the front one fail the
    depth test when it blends."""
    prepass = draw.prepass_shader
    prepass.bind()
    prepass.uniform_block("frame_block", frame_ubo)
    prepass.uniform_float("model_matrix", draw.model)
    gpu.state.color_mask_set(False, False, False, False)
    gpu.state.blend_set("NONE")
    gpu.state.depth_mask_set(True)
    try:
        draw.batch.draw(prepass)
        ctx.draw_calls += 1
    finally:
        gpu.state.color_mask_set(True, True, True, True)
