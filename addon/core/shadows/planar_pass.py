"""The planar-shadow pass (Blinn 1988, thesis 7.2.1; planned in planar_plan.py): per AA
sample, the receivers' depth, then every caster flattened onto each receiver's plane into the
light's screen-space shadow mask. Anti-shadows (casters behind the plane or beyond a point
light) are rejected in the shader."""

import gpu

from ..blocks import FRAME, PLANAR_PASS, gl_matrix, light_in_plane, pack_planar_pass
from ..graph.gpu_passes import GpuPass
from ..limits import MATERIAL_TEXTURES_MAX
from ..shader_sources import join_sources
from ..surface.draws import draw_surfaces
from ..surface.sample_camera import sample_frame
from ..variant import DEPTH_ONLY
from .caster_alpha import add_alpha_inputs, bind_caster_alpha, caster_alpha, caster_textures
from .screen_masks import MASK_DEPTH, shadow_mask

# Window-depth tolerance between the flattened caster and the receiver it lies on: both are
# the same plane, so they differ by rounding (~1e-7); 1e-5 still rejects anything 0.1 mm off
# the plane at 10 m with a 0.1 m near clip.
PLANAR_DEPTH_EPSILON = 1.0e-5
# Mixed into a transparent caster's hash seed in the planar pass (any large odd constant).
PLANAR_SEED_SALT = 0x5BD1E995


def planar_pass_info(alpha_graph=None) -> gpu.types.GPUShaderCreateInfo:
    """The flattened-caster shader; with `alpha_graph` (a transparent caster, caster_alpha.py)
    one that keeps a fraction alpha of its fragments, hashed per AA sample as the surfaces'."""
    iface = gpu.types.GPUStageInterfaceInfo("lucent_planar_iface")
    iface.smooth("FLOAT", "v_side")
    info = gpu.types.GPUShaderCreateInfo()
    info.define("LUCENT_PLANAR_DEPTH_EPSILON", repr(PLANAR_DEPTH_EPSILON))
    info.vertex_in(0, "VEC3", "position")
    info.push_constant("MAT4", "model_matrix")
    library, generated = [], ""
    typedefs = PLANAR_PASS.typedef()
    if alpha_graph is not None:
        library, generated = add_alpha_inputs(info, iface, alpha_graph, "common/alpha_hash.glsl")
        typedefs += FRAME.typedef()  # the AA sample the hash is stratified over
        info.uniform_buf(1, "FrameBlock", "frame_block")
    info.typedef_source(typedefs)
    info.vertex_out(iface)
    info.uniform_buf(0, "PlanarPassBlock", "planar_pass")
    info.sampler(0 if alpha_graph is None else MATERIAL_TEXTURES_MAX, "DEPTH_2D", "receiver_depth")
    info.fragment_out(0, "FLOAT", "out_mask")
    info.vertex_source(join_sources(["shadows/planar_shadow_vert.glsl"]))
    info.fragment_source(join_sources(library, generated, ["shadows/planar_shadow_frag.glsl"]))
    return info


class PlanarMaskPass(GpuPass):
    kind = "planar_shadow_mask"

    def execute(self, node, ctx):
        planar, snapshot = ctx.frame.planar, ctx.snapshot
        view_projection, frame_ubo = sample_frame(ctx, node)
        receivers = [d for d in ctx.depth_draws(DEPTH_ONLY) if d.instance_index in planar.receivers]
        casters = [
            (
                i,
                snapshot.instances[i],
                self.renderer.meshes.get(snapshot.meshes[snapshot.instances[i].mesh_key]),
            )
            for i in planar.casters
        ]
        depth = ctx.texture(MASK_DEPTH)
        depth_fb = ctx.framebuffer(depth=MASK_DEPTH)
        with depth_fb.bind():
            depth_fb.clear(depth=1.0)
            draw_surfaces(ctx, receivers, frame_ubo)
        mask_fb = None
        for slot, light_index in enumerate(planar.lights):
            light = snapshot.lights[light_index]
            mask_fb = ctx.framebuffer(colors=(shadow_mask(slot),))
            with mask_fb.bind():
                mask_fb.clear(color=(0.0, 0.0, 0.0, 0.0))
                gpu.state.blend_set("ADDITIVE_PREMULT")
                try:
                    for plane in planar.receivers.values():
                        if light_in_plane(plane, light):
                            continue  # no shadow on it
                        # Keep the buffer alive until the draws below have used it.
                        ubo = gpu.types.GPUUniformBuf(
                            pack_planar_pass(view_projection, plane, light)
                        )
                        self._draw_casters(ctx, casters, ubo, frame_ubo, depth)
                finally:
                    gpu.state.blend_set("NONE")
        return mask_fb

    def _draw_casters(self, ctx, casters, ubo, frame_ubo, depth):
        """Every caster flattened onto one plane: an opaque slot by one shader, a transparent
        one (caster_alpha.py) by its alpha's; a shader is bound once for the draws in a row
        that use it, as in map_pass."""
        current = None
        for index, instance, gpu_mesh in casters:
            model = gl_matrix(instance.matrix_world).tolist()
            for slot, batch, _count in gpu_mesh.batches:
                alpha, slots = caster_alpha(ctx.snapshot, instance, slot)
                shader = self.renderer.shaders.get(
                    ("planar_shadow", alpha), lambda alpha=alpha: planar_pass_info(alpha)
                )
                if shader is not current:
                    shader.bind()
                    shader.uniform_sampler("receiver_depth", depth)
                    shader.uniform_block("planar_pass", ubo)
                    if alpha is not None:
                        shader.uniform_block("frame_block", frame_ubo)
                    current = shader
                shader.uniform_float("model_matrix", model)
                if alpha is not None:
                    textures = caster_textures(self.renderer, ctx.snapshot, slots)
                    # Its own seed: the same as the caster's surface would drop the shadow's
                    # fragments exactly where the camera sees through the caster.
                    bind_caster_alpha(shader, index ^ PLANAR_SEED_SALT, textures)
                batch.draw(shader)
                ctx.draw_calls += 1
