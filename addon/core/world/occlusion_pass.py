"""The GPU side of the world light's occlusion (occlusion_plan.py): the frame's depth at the
pixel centres (the surfaces' depth-only draws), then GTAO over it
(shaders/world/occlusion_frag.glsl), or the sky maps read at its points
(shaders/world/sky_occlusion_frag.glsl, sky_pass.py), into the visibility target."""

import gpu
import numpy as np

from ..blocks import SKY, gl_matrix, pack_sky
from ..gpu.fullscreen import fullscreen_vertex_stage
from ..graph.gpu_passes import GpuPass
from ..limits import AO_MAX_PIXELS, SKY_DIRECTIONS
from ..shader_sources import join_sources
from ..surface.draws import draw_surfaces
from ..surface.sample_camera import sample_frame
from ..variant import DEPTH_ONLY
from .occlusion_plan import OCCLUSION_DEPTH, WORLD_OCCLUSION
from .sky_pass import sky_shares
from .sky_plan import SKY_ATLAS

# Slices a pixel searches (turned per pixel), depth samples per side of each, the farthest a
# search reaches on screen (pixels), and the sine of the elevation above the tangent plane below
# which a depth sample is the surface itself.
AO_DEFINES = {
    "LUCENT_AO_DIRECTIONS": "6",
    "LUCENT_AO_STEPS": "8",
    "LUCENT_AO_MAX_PIXELS": f"{float(AO_MAX_PIXELS)}",
    "LUCENT_AO_TANGENT_BIAS": "0.05",
}


# The sky maps' lookups (texels of each map's own size): the point's offset along the normal,
# the constant part of the depth slack, and the most the slope adds (tan of a grazing light).
SKY_DEFINES = {
    "LUCENT_SKY_DIRECTIONS": str(SKY_DIRECTIONS),
    "LUCENT_SKY_NORMAL_OFFSET": "1.5",
    "LUCENT_SKY_BIAS": "1.0",
    "LUCENT_SKY_SLOPE_MAX": "4.0",
}


def occlusion_info(sky: bool) -> gpu.types.GPUShaderCreateInfo:
    """GTAO, or with `sky` the sky maps' visibility."""
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    for name, value in (SKY_DEFINES if sky else AO_DEFINES).items():
        info.define(name, value)
    # 96 bytes (GTAO 104): Blender guarantees 128 of push constants (two matrices and a
    # vector warned).
    info.push_constant("MAT4", "inverse_projection")
    info.push_constant("VEC4", "occlusion_params")
    if not sky:
        info.push_constant("VEC2", "pixel_origin")  # its noise's pixel in the whole frame
    info.sampler(0, "DEPTH_2D", "scene_depth")
    if sky:
        info.typedef_source(SKY.typedef())
        info.uniform_buf(0, "SkyBlock", "sky")
        info.sampler(1, "FLOAT_2D_ARRAY", "sky_atlas")
    info.fragment_out(0, "FLOAT", "out_occlusion")
    main = "world/sky_occlusion_frag.glsl" if sky else "world/occlusion_frag.glsl"
    info.fragment_source(
        join_sources(
            ["common/guards.glsl", "lighting/occlusion.glsl", "world/depth_geometry.glsl", main]
        )
    )
    return info


class WorldOcclusionPass(GpuPass):
    kind = "world_occlusion"

    def __init__(self, renderer):
        super().__init__(renderer)
        self._shares = (None, None)  # (the world bake's key, the sky directions' shares)

    def free(self):
        self._shares = (None, None)

    def _sky_block(self, ctx):
        bake = ctx.renderer.world_bake
        radiance = bake.coarse_radiance() if ctx.snapshot.world.graph is not None else None
        key = bake.key if radiance is not None else None
        if self._shares[1] is None or self._shares[0] != key:
            self._shares = (key, sky_shares(ctx.frame.sky.directions, radiance))
        view_to_world = np.linalg.inv(np.asarray(ctx.camera.view_matrix, np.float64))
        return gpu.types.GPUUniformBuf(pack_sky(view_to_world, ctx.frame.sky, self._shares[1]))

    def execute(self, node, ctx):
        # At the pixel centres and the lens's centre: one mask for all the frame's samples.
        _view_projection, frame_ubo = sample_frame(ctx, node, through_lens=False)
        graph, camera = ctx.graph, ctx.camera
        projection = np.asarray(camera.projection_matrix, dtype=np.float64)
        depth_fb = ctx.framebuffer(depth=OCCLUSION_DEPTH)
        with depth_fb.bind():
            depth_fb.clear(depth=1.0)
            draw_surfaces(ctx, ctx.depth_draws(DEPTH_ONLY), frame_ubo)
        sky = ctx.frame.sky is not None
        shader = self.renderer.shaders.get(("world_occlusion", sky), lambda: occlusion_info(sky))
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
            # In float64: a tile's width times its cropped scale is its frame's, to the bit.
            pixels_per_unit = 0.5 * graph.width * abs(float(projection[0, 0]))
            shader.uniform_float(
                "occlusion_params",
                (distance, float(camera.is_orthographic), pixels_per_unit, 0.0),
            )
            if not sky:
                origin = tuple(float(v) for v in camera.pixel_origin)
                shader.uniform_float("pixel_origin", origin)
            shader.uniform_sampler("scene_depth", ctx.texture(OCCLUSION_DEPTH))
            if sky:
                # Kept until the draw: a freed GPUUniformBuf leaves the block zero.
                sky_block = self._sky_block(ctx)
                shader.uniform_block("sky", sky_block)
                shader.uniform_sampler("sky_atlas", ctx.texture(SKY_ATLAS))
            self.renderer.fullscreen_triangle(shader).draw(shader)
        return fb
