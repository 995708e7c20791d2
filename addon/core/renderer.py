"""Runs a frame plan on the GPU: the one renderer behind F12, batch renders and the viewport."""

import time
from dataclasses import dataclass, field

import gpu
import numpy as np
from gpu_extras.batch import batch_for_shader

from . import shader_variants
from .aa_pattern import jitter_projection, sample_offsets
from .frame_plan import ACCUMULATE_BATCH, DEFAULT_MATERIAL, plan_frame
from .frame_targets import BACKGROUND_DEPTH, FrameTargets
from .gpu_meshes import GpuMeshCache
from .gpu_textures import GpuTextureCache
from .light_block import KIND_CODES, pack_lights
from .material_block import pack_material
from .planar_shadows import planar_block, planar_pass_info
from .shader_library import ShaderCache
from .shadow_maps import ShadowMaps, pack_shadow_block
from .shadow_volume_pass import count_shadow_volume, volume_projection
from .shadow_volume_plan import VOLUME_LIGHTS_MAX


def _gl_matrix(m) -> list:
    """Column-major flat list, as the gpu module's uniform_float expects for a mat4."""
    return np.asarray(m, dtype=np.float32).T.ravel().tolist()


# The depth pass draws everything with the cheapest shader, writing camera depth only.
DEPTH_PASS_VARIANT = ("LUCENT_HOLDOUT", "LUCENT_CAMERA_DEPTH")


def _frame_block(camera, view_projection) -> np.ndarray:
    """FrameBlock (std140): two column-major mat4, the eye position and the view axis."""
    camera_to_world = np.linalg.inv(np.asarray(camera.view_matrix, dtype=np.float64))
    position = np.append(camera_to_world[:3, 3], 0.0 if camera.is_orthographic else 1.0)
    forward = np.append(-camera_to_world[:3, 2] / np.linalg.norm(camera_to_world[:3, 2]), 0.0)
    return np.concatenate(
        [np.asarray(m, dtype=np.float32).T.ravel() for m in (camera.view_matrix, view_projection)]
        + [position.astype(np.float32), forward.astype(np.float32)]
    )


@dataclass
class PreparedDraw:
    """One draw resolved to GPU objects and uniforms, once per frame."""

    shader: object
    batch: object
    model: list
    normal: list
    material_ubo: object = None  # None: a holdout (no lighting, no material)
    texture: object = None
    flip_winding: bool = False
    shadowed: bool = False  # the variant reads the shadow atlas
    shadow_masks: bool = False  # the variant reads the screen-space shadow masks
    instance_index: int = -1


def read_texture(texture, channels: int) -> np.ndarray:
    """(height, width, channels) float32, rows bottom-up.

    The gpu Buffer's multi-dimensional buffer protocol has wrong strides in Blender 5.0,
    so it is flattened before NumPy sees it.
    """
    buffer = texture.read()
    buffer.dimensions = texture.width * texture.height * channels
    return np.asarray(buffer, dtype=np.float32).reshape(texture.height, texture.width, channels)


@dataclass
class FrameOutput:
    targets: FrameTargets
    plan: object
    stats: dict = field(default_factory=dict)
    cancelled: bool = False  # should_stop() said so before every sample was drawn

    @property
    def color_texture(self):
        return self.targets.accum if self.plan.samples > 1 else self.targets.sample_colors[0]

    def read_color(self) -> np.ndarray:
        return read_texture(self.color_texture, 4)

    def read_depth(self) -> np.ndarray:
        return read_texture(self.targets.depth_out, 1)[..., 0]


class _PassTimer:
    """Milliseconds per pass. GPU calls return before the work is done, so with `sync`
    each pass ends with a one-pixel readback that waits for it."""

    def __init__(self, sync: bool):
        self.sync = sync
        self.passes = []

    def run(self, name, framebuffer, work):
        start = time.perf_counter()
        with framebuffer.bind():
            work(framebuffer)
            if self.sync:
                framebuffer.read_color(0, 0, 1, 1, 4, 0, "FLOAT")
        self.passes.append({"name": name, "ms": 1000.0 * (time.perf_counter() - start)})


class Renderer:
    def __init__(self):
        self.shaders = ShaderCache()
        self.meshes = GpuMeshCache()
        self.textures = GpuTextureCache()
        self.shadow_maps = ShadowMaps()
        self._volume_targets = None
        self._targets = None
        self._fullscreen = None

    def free(self):
        self.shaders.clear()
        self.meshes.clear()
        self.textures.clear()
        self.shadow_maps.free()
        self._volume_targets = None
        self._targets = None
        self._fullscreen = None

    def _frame_targets(self, width, height, batch) -> FrameTargets:
        t = self._targets
        if t is None or t.size != (width, height) or t.batch != batch:
            self._targets = None  # release the old ones before allocating
            self._targets = FrameTargets(width, height, batch)
        return self._targets

    def render(self, snapshot, camera, settings, *, progress=None, should_stop=None, sync=False):
        """Render `snapshot` from `camera`; returns a FrameOutput (GPU textures + stats)."""
        start = time.perf_counter()
        compiled_before = self.shaders.compiled_count
        plan = plan_frame(snapshot, camera, settings)
        batch = min(plan.samples, ACCUMULATE_BATCH)
        targets = self._frame_targets(plan.width, plan.height, batch)
        timer = _PassTimer(sync)
        # Premultiplied alpha: a transparent film shows nothing, not the world colour.
        background = (
            (0.0, 0.0, 0.0, 0.0)
            if settings.film_transparent
            else (*np.asarray(snapshot.world_color, dtype=np.float32)[:3], 1.0)
        )
        offsets = sample_offsets(plan.samples, settings.filter_size)
        draws = self._prepare_draws(snapshot, plan) if plan.draws else []
        light_ubo = gpu.types.GPUUniformBuf(pack_lights(snapshot.lights, snapshot.world_color))
        shadows = None
        if plan.draws and plan.shadows.layers:
            self.shadow_maps.update(self, snapshot, plan.shadows, timer)
            shadows = (
                gpu.types.GPUUniformBuf(pack_shadow_block(plan.shadows, snapshot.lights, settings)),
                self.shadow_maps.atlas,
            )
        # Keep the meshes this frame drew or cast shadows with.
        self.meshes.keep_only(
            {d.mesh_key for d in plan.draws}
            | {i.mesh_key for i in snapshot.instances if i.casts_shadow}
        )
        draw_calls = 0
        cancelled = False

        targets.depth_out.clear(format="FLOAT", value=(BACKGROUND_DEPTH,))
        if "depth" in plan.passes:
            timer.run(
                "depth", targets.depth_fb, lambda f: self._draw_depth(draws, camera, f, light_ubo)
            )
            draw_calls += len(draws)

        for s in range(plan.samples):
            if should_stop is not None and should_stop():
                cancelled = True
                break
            view_projection = (
                jitter_projection(camera.projection_matrix, offsets[s], plan.width, plan.height)
                @ camera.view_matrix
            )
            frame_ubo = gpu.types.GPUUniformBuf(_frame_block(camera, view_projection))
            masks = None
            if plan.volumes is not None and plan.volumes.volumes:
                masks = self._count_volumes(plan, draws, camera, offsets[s], s, timer)
                draw_calls += len(draws) + sum(len(v) for v in plan.volumes.volumes.values())
            elif plan.planar is not None and plan.planar.lights:
                masks = self._planar_masks(plan, snapshot, draws, camera, offsets[s], s, timer)

            def draw_sample(framebuffer, frame_ubo=frame_ubo, masks=masks):
                framebuffer.clear(color=background, depth=1.0)
                self._draw_surfaces(draws, frame_ubo, light_ubo, shadows, masks)

            slot = s % batch
            timer.run(
                f"{'surface' if draws else 'background'}[{s}]",
                targets.sample_fbs[slot],
                draw_sample,
            )
            draw_calls += len(draws)
            if plan.samples > 1 and (slot == batch - 1 or s == plan.samples - 1):
                timer.run(
                    f"accumulate[{s // batch}]",
                    targets.accum_fb,
                    lambda f, n=slot + 1, first=s < batch: self._accumulate(
                        targets, n, 1.0 / plan.samples, first
                    ),
                )
                draw_calls += 1
            if progress is not None:
                progress((s + 1) / plan.samples)

        stats = {
            "width": plan.width,
            "height": plan.height,
            "samples": plan.samples,
            "passes": timer.passes,
            "draw_calls": draw_calls,
            "triangles": plan.triangle_count * plan.samples,
            "objects_culled": plan.culled_count,
            "shader_variants_compiled": self.shaders.compiled_count - compiled_before,
            "total_ms": 1000.0 * (time.perf_counter() - start),
        }
        return FrameOutput(targets=targets, plan=plan, stats=stats, cancelled=cancelled)

    # -- geometry -------------------------------------------------------------------------

    def _prepare_draws(self, snapshot, plan):
        """Resolve each draw to GPU objects and uniforms once per frame, not per sample."""
        used_textures, prepared = set(), []
        gpu_meshes, material_ubos = {}, {}
        # Unrolled light list, except with no lights (the shader would then drop normal_matrix,
        # which _draw_surfaces sets) or more than STATIC_LIGHTS_MAX: a loop over the block.
        light_kinds = None
        if 0 < len(snapshot.lights) <= shader_variants.STATIC_LIGHTS_MAX:
            light_kinds = tuple(KIND_CODES[light.kind] for light in snapshot.lights)
        for item in plan.draws:
            mesh = snapshot.meshes[item.mesh_key]
            if item.mesh_key not in gpu_meshes:
                gpu_meshes[item.mesh_key] = self.meshes.get(mesh)
            batch = next(
                b for slot, b, _n in gpu_meshes[item.mesh_key].batches if slot == item.slot
            )
            instance = snapshot.instances[item.instance_index]
            material = snapshot.materials.get(item.material_key) or DEFAULT_MATERIAL
            shaded = "LUCENT_HOLDOUT" not in item.variant
            texture = None
            if "LUCENT_BASE_TEXTURE" in item.variant:
                texture = self.textures.get(snapshot.textures[material.base_texture])
                used_textures.add(material.base_texture)
            kinds = light_kinds if shaded else None
            shader = self.shaders.get(
                ("surface", item.variant, kinds),
                lambda v=item.variant, k=kinds: shader_variants.surface_info(v, k),
            )
            if shaded and material.key not in material_ubos:
                material_ubos[material.key] = gpu.types.GPUUniformBuf(pack_material(material))
            model = instance.matrix_world
            try:
                normal_matrix = np.linalg.inv(model[:3, :3]).T
            except np.linalg.LinAlgError:
                normal_matrix = np.zeros((3, 3))  # a zero-scale object: safe_normalize gives 0
            prepared.append(
                PreparedDraw(
                    shader=shader,
                    batch=batch,
                    model=_gl_matrix(model),
                    normal=_gl_matrix(normal_matrix),
                    material_ubo=material_ubos[material.key] if shaded else None,
                    texture=texture,
                    flip_winding=item.flip_winding,
                    shadowed="LUCENT_SHADOWS" in item.variant,
                    shadow_masks="LUCENT_SHADOW_MASKS" in item.variant,
                    instance_index=item.instance_index,
                )
            )
        self.textures.keep_only(used_textures)
        return prepared

    def _draw_surfaces(self, draws, frame_ubo, light_ubo, shadows=None, masks=None):
        gpu.state.depth_test_set("LESS_EQUAL")
        gpu.state.depth_mask_set(True)
        current = None
        try:
            # Uniforms a variant compiles out (a holdout has no lights) must not be set.
            for draw in draws:
                shader = draw.shader
                shaded = draw.material_ubo is not None
                if shader is not current:
                    shader.bind()
                    shader.uniform_block("frame_block", frame_ubo)
                    if shaded:
                        shader.uniform_block("light_block", light_ubo)
                    if draw.shadowed:
                        shader.uniform_block("shadow_block", shadows[0])
                        shader.uniform_sampler("shadow_atlas", shadows[1])
                    if draw.shadow_masks:
                        for slot, mask in enumerate(masks):
                            shader.uniform_sampler(f"shadow_mask_{slot}", mask)
                    current = shader
                shader.uniform_float("model_matrix", draw.model)
                if shaded:
                    shader.uniform_float("normal_matrix", draw.normal)
                    shader.uniform_block("material_block", draw.material_ubo)
                if draw.texture is not None:
                    shader.uniform_sampler("base_texture", draw.texture)
                gpu.state.front_facing_set(draw.flip_winding)
                draw.batch.draw(shader)
        finally:
            gpu.state.front_facing_set(False)
            gpu.state.depth_test_set("NONE")
            gpu.state.depth_mask_set(False)

    def _mask_targets(self, width, height):
        """Scene depth and one R32F screen-space shadow mask per mask light, reused."""
        t = self._volume_targets
        if t is None or t[0].width != width or t[0].height != height:
            depth = gpu.types.GPUTexture((width, height), format="DEPTH_COMPONENT32F")
            masks = [
                gpu.types.GPUTexture((width, height), format="R32F")
                for _ in range(VOLUME_LIGHTS_MAX)
            ]
            self._volume_targets = (depth, masks, gpu.types.GPUFrameBuffer(depth_slot=depth))
        return self._volume_targets

    def _depth_draws(self, draws):
        holdout = self.shaders.get(
            ("surface", DEPTH_PASS_VARIANT, None),
            lambda: shader_variants.surface_info(DEPTH_PASS_VARIANT),
        )
        return [
            PreparedDraw(
                holdout,
                d.batch,
                d.model,
                d.normal,
                flip_winding=d.flip_winding,
                instance_index=d.instance_index,
            )
            for d in draws
        ]

    def _planar_masks(self, plan, snapshot, draws, camera, offset, sample, timer):
        """This sample's planar shadows (Blinn 1988) per light: the receivers' depth, then
        every caster flattened onto every receiver plane into the light's mask."""
        depth, masks, depth_fb = self._mask_targets(plan.width, plan.height)
        projection = jitter_projection(camera.projection_matrix, offset, plan.width, plan.height)
        view_projection = projection @ camera.view_matrix
        receivers = [
            d for d in self._depth_draws(draws) if d.instance_index in plan.planar.receivers
        ]
        frame_ubo = gpu.types.GPUUniformBuf(_frame_block(camera, view_projection))
        shader = self.shaders.get(("planar_shadow", ()), planar_pass_info)
        casters = [
            (
                snapshot.instances[i],
                self.meshes.get(snapshot.meshes[snapshot.instances[i].mesh_key]),
            )
            for i in plan.planar.casters
        ]

        def draw(framebuffer):
            framebuffer.clear(depth=1.0)
            self._draw_surfaces(receivers, frame_ubo, None)
            for slot, light_index in enumerate(plan.planar.lights):
                light = snapshot.lights[light_index]
                mask_fb = gpu.types.GPUFrameBuffer(color_slots=(masks[slot],))
                with mask_fb.bind():
                    mask_fb.clear(color=(0.0, 0.0, 0.0, 0.0))
                    gpu.state.blend_set("ADDITIVE_PREMULT")
                    try:
                        shader.bind()
                        shader.uniform_sampler("receiver_depth", depth)
                        for plane in plan.planar.receivers.values():
                            block = planar_block(view_projection, plane, light)
                            if abs(float(block[16:20] @ block[20:24])) < 1e-9:
                                continue  # the light lies in the plane: no shadow on it
                            # Keep the buffer alive until the draws below have used it.
                            ubo = gpu.types.GPUUniformBuf(block)
                            shader.uniform_block("planar_pass", ubo)
                            for instance, gpu_mesh in casters:
                                shader.uniform_float(
                                    "model_matrix", _gl_matrix(instance.matrix_world)
                                )
                                for _slot, batch, _count in gpu_mesh.batches:
                                    batch.draw(shader)
                    finally:
                        gpu.state.blend_set("NONE")

        timer.run(f"planar_shadows[{sample}]", depth_fb, draw)
        return masks[: len(plan.planar.lights)]

    def _count_volumes(self, plan, draws, camera, offset, sample, timer):
        """This sample's shadow-volume count per light (Heidmann 1991, z-fail where the camera
        may be inside): the scene's depth through the jittered, infinite-far projection, then
        +-1 per volume face into an R32F mask; a pixel is shadowed where the count is > 0."""
        width, height = plan.width, plan.height
        depth, masks, depth_fb = self._mask_targets(width, height)
        projection = jitter_projection(camera.projection_matrix, offset, width, height)
        view_projection = volume_projection(projection, camera.is_orthographic) @ camera.view_matrix
        depth_draws = self._depth_draws(draws)
        frame_ubo = gpu.types.GPUUniformBuf(_frame_block(camera, view_projection))

        def count(framebuffer):
            framebuffer.clear(depth=1.0)
            self._draw_surfaces(depth_draws, frame_ubo, None)
            for slot, light in enumerate(sorted(plan.volumes.volumes)):
                count_shadow_volume(
                    depth,
                    view_projection,
                    plan.volumes.volumes[light],
                    "AUTO",
                    target=masks[slot],
                    shaders=self.shaders,
                )

        timer.run(f"shadow_volumes[{sample}]", depth_fb, count)
        return masks[: len(plan.volumes.volumes)]

    def _draw_depth(self, draws, camera, framebuffer, light_ubo):
        """Camera depth at pixel centres into depth_out, with the cheap holdout shader."""
        framebuffer.clear(depth=1.0)
        frame_ubo = gpu.types.GPUUniformBuf(
            _frame_block(camera, camera.projection_matrix @ camera.view_matrix)
        )
        # The holdout also writes zero colour into sample_colors[0]; every sample clears it.
        self._draw_surfaces(self._depth_draws(draws), frame_ubo, light_ubo)

    # -- accumulation -----------------------------------------------------------------------

    def _fullscreen_batch(self, shader):
        if self._fullscreen is None:
            corners = [(-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0)]
            self._fullscreen = batch_for_shader(shader, "TRIS", {"corner": corners})
        return self._fullscreen

    def _accumulate(self, targets, count, weight, first):
        """Add the first `count` sample targets, times `weight`, into the accumulation; the
        first batch overwrites it, which saves clearing it and blending onto zeros."""
        shader = self.shaders.get(
            ("accumulate", count), lambda: shader_variants.accumulate_info(count)
        )
        gpu.state.blend_set("NONE" if first else "ADDITIVE_PREMULT")
        try:
            shader.bind()
            shader.uniform_float("sample_weight", weight)
            for i in range(count):
                shader.uniform_sampler(f"sample_{i}", targets.sample_colors[i])
            self._fullscreen_batch(shader).draw(shader)
        finally:
            gpu.state.blend_set("NONE")
