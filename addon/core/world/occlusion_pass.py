"""The GPU side of the world light's occlusion (occlusion_plan.py): the frame's depth at the
pixel centres (the surfaces' depth-only draws), then GTAO over it
(shaders/world/occlusion_frag.glsl) into the visibility target."""

import gpu
import numpy as np

from ..blocks import gl_matrix
from ..gpu.fullscreen import fullscreen_vertex_stage
from ..graph.gpu_passes import GpuPass
from ..shader_sources import join_sources
from ..surface.draws import draw_surfaces
from ..surface.sample_camera import sample_frame
from ..variant import DEPTH_ONLY
from .occlusion_plan import OCCLUSION_DEPTH, WORLD_OCCLUSION

# Slices a pixel searches (turned per pixel), depth samples per side of each, the farthest a
# search reaches on screen (pixels), and the sine of the elevation above the tangent plane below
# which a depth sample is the surface itself.
AO_DEFINES = {
    "LUCENT_AO_DIRECTIONS": "6",
    "LUCENT_AO_STEPS": "8",
    "LUCENT_AO_MAX_PIXELS": "256.0",
    "LUCENT_AO_TANGENT_BIAS": "0.05",
}


def occlusion_info() -> gpu.types.GPUShaderCreateInfo:
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    for name, value in AO_DEFINES.items():
        info.define(name, value)
    # 96 bytes: Blender guarantees 128 of push constants (two matrices and a vector warned).
    info.push_constant("MAT4", "inverse_projection")
    info.push_constant("VEC4", "occlusion_params")
    info.sampler(0, "DEPTH_2D", "scene_depth")
    info.fragment_out(0, "FLOAT", "out_occlusion")
    info.fragment_source(
        join_sources(["common/guards.glsl", "lighting/occlusion.glsl", "world/occlusion_frag.glsl"])
    )
    return info


class WorldOcclusionPass(GpuPass):
    kind = "world_occlusion"

    def execute(self, node, ctx):
        _view_projection, frame_ubo = sample_frame(ctx, node)  # at the pixel centres
        graph, camera = ctx.graph, ctx.camera
        projection = np.asarray(camera.projection_matrix, dtype=np.float64)
        depth_fb = ctx.framebuffer(depth=OCCLUSION_DEPTH)
        with depth_fb.bind():
            depth_fb.clear(depth=1.0)
            draw_surfaces(ctx, ctx.depth_draws(DEPTH_ONLY), frame_ubo)
        shader = self.renderer.shaders.get(("world_occlusion",), occlusion_info)
        fb = ctx.framebuffer(colors=(WORLD_OCCLUSION,))
        with fb.bind():
            gpu.state.viewport_set(0, 0, graph.width, graph.height)
            gpu.state.depth_test_set("NONE")
            gpu.state.blend_set("NONE")
            shader.bind()
            shader.uniform_float(
                "inverse_projection", gl_matrix(np.linalg.inv(projection)).tolist()
            )
            distance = float(ctx.snapshot.world.occlusion_distance)
            shader.uniform_float(
                "occlusion_params",
                (distance, float(camera.is_orthographic), float(abs(projection[0, 0])), 0.0),
            )
            shader.uniform_sampler("scene_depth", ctx.texture(OCCLUSION_DEPTH))
            self.renderer.fullscreen_triangle(shader).draw(shader)
        return fb
