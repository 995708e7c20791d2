"""Motion blur reconstructed from one frame (post_plan.py _plan_motion; McGuire et al. 2012;
shaders/post/velocity_*.glsl, motion_tiles_frag.glsl, motion_reconstruct_frag.glsl; twin
reference/motion.py): the surfaces' motion over the shutter from where each object and the
camera are at its opening and closing (post_options.MotionVelocity), its tiles' largest, the
reconstruction along them."""

import gpu
import numpy as np

from ..aa_pattern import jitter_projection
from ..blocks import MOTION, pack_motion
from ..graph.gpu_passes import GpuPass
from ..shader_sources import join_sources
from .post_plan import MOTION_BUFFER, MOTION_DEPTH
from .post_shaders import draw_post

# What the motion buffer holds where no surface is: no motion, far away.
STILL_FAR = (0.0, 0.0, 1.0e10, 0.0)


def motion_buffer_info(vector=False):
    """The motion buffer's shader; `vector`: Blender's Vector pass instead (surface/vector_pass.py)."""
    iface = gpu.types.GPUStageInterfaceInfo("lucent_motion_iface")
    iface.smooth("VEC4", "v_open")
    iface.smooth("VEC4", "v_close")
    iface.smooth("FLOAT", "v_depth")
    info = gpu.types.GPUShaderCreateInfo()
    if vector:
        info.define("LUCENT_VECTOR_PASS", "1")
    info.vertex_in(0, "VEC3", "position")
    info.vertex_out(iface)
    info.typedef_source(MOTION.typedef())
    info.uniform_buf(0, "MotionBlock", "motion_block")
    info.fragment_out(0, "VEC4", "out_motion")
    info.vertex_source(join_sources(["post/velocity_vert.glsl"]))
    info.fragment_source(join_sources(["post/velocity_frag.glsl"]))
    return info


def draw_matrices(instance, velocity, view, projection, width, height, crop=None):
    """(current, open, close object-to-clip matrices, depth row) of one instance; `crop`: the
    part of the frame this image is (a tile's crop, applied to the opening's and closing's
    view-projections, which are the whole frame's)."""
    model = np.asarray(instance.matrix_world, np.float64)
    opened, closed = velocity.instances.get(instance.motion_key, (model, model))
    current = projection @ view @ model
    depth_row = -(view @ model)[2]
    crop = np.eye(4) if crop is None else crop
    return (
        current,
        crop @ np.asarray(velocity.view_projection_open) @ opened,
        crop @ np.asarray(velocity.view_projection_close) @ closed,
        depth_row,
    )


def draw_moving_surfaces(ctx, shader, velocity, view, projection, crop=None):
    """Every depth-writing draw's instances with their motion (draw_matrices) by `shader`
    into the bound framebuffer, with depth test and writes."""
    width, height = ctx.graph.width, ctx.graph.height
    blocks = []  # kept until the draws are done: a freed block reads as zeros
    gpu.state.depth_test_set("LESS_EQUAL")
    gpu.state.depth_mask_set(True)
    gpu.state.blend_set("NONE")
    shader.bind()
    try:
        for draw, index in (
            (d, i) for d in ctx.draws for i in (d.instances or (d.instance_index,))
        ):
            if draw.variant.alpha == "BLENDED":
                continue  # writes no depth: what it covers keeps its motion
            instance = ctx.snapshot.instances[index]
            matrices = draw_matrices(instance, velocity, view, projection, width, height, crop)
            block = gpu.types.GPUUniformBuf(pack_motion(*matrices, width, height))
            blocks.append(block)
            shader.uniform_block("motion_block", block)
            draw.batch.draw(shader)
            ctx.draw_calls += 1
    finally:
        gpu.state.depth_test_set("NONE")
        gpu.state.depth_mask_set(False)


class MotionBufferPass(GpuPass):
    kind = "motion_buffer"

    def execute(self, node, ctx):
        camera, graph = ctx.camera, ctx.graph
        view = np.asarray(camera.view_matrix, np.float64)
        projection = jitter_projection(
            camera.projection_matrix, node.offset, graph.width, graph.height
        )
        ctx.texture(MOTION_BUFFER).clear(format="FLOAT", value=STILL_FAR)
        shader = self.renderer.shaders.get(("motion_buffer",), motion_buffer_info)
        fb = ctx.framebuffer(depth=MOTION_DEPTH, colors=(MOTION_BUFFER,))
        with fb.bind():
            fb.clear(depth=1.0)
            draw_moving_surfaces(ctx, shader, node.velocity, view, projection)
        return fb


class MotionTilesPass(GpuPass):
    kind = "motion_tiles"

    def execute(self, node, ctx):
        defines = [("LUCENT_MOTION_TILE", str(node.tile))]
        if not node.neighbors:
            defines.append(("LUCENT_TILE_MAX", "1"))
        return draw_post(self, ctx, node, "motion_tiles_frag.glsl", defines=defines)


class MotionReconstructPass(GpuPass):
    kind = "motion_reconstruct"

    def execute(self, node, ctx):
        velocity = node.velocity
        return draw_post(
            self,
            ctx,
            node,
            "motion_reconstruct_frag.glsl",
            samplers=("frame_color", "motion", "neighbor_max"),
            defines=(
                ("LUCENT_MOTION_TILE", str(int(velocity.max_blur))),
                ("LUCENT_MOTION_SAMPLES", str(int(velocity.samples))),
            ),
            push=(("VEC4", "motion_params"),),
            bind=lambda shader: shader.uniform_float(
                "motion_params", (float(velocity.max_blur), 0.0, 0.0, 0.0)
            ),
        )
