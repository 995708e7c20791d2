"""The passes that shade surfaces: one AA sample of every draw (SurfacePass) and the Z pass
(CameraDepthPass, camera depth at pixel centres)."""

import gpu
import numpy as np

from ..blocks import pack_frame
from ..graph.gpu_passes import GpuPass
from ..variant import CAMERA_DEPTH, GEOMETRY_BUFFER
from ..world.background import draw_background, shows_world_graph
from .draws import draw_surfaces
from .sample_camera import sample_frame
from .surface_plan import SCENE_DEPTH, Z_PASS, group_sample

BACKGROUND_DEPTH = 1.0e10  # what Cycles writes to the Z pass where no surface is hit
# What the geometry buffer (GEOMETRY_BUFFER) holds where no surface is: no normal, far
# (reference/outline.py BACKGROUND_DEPTH), no object.
GEOMETRY_BACKGROUND = (0.0, 0.0, 1.0e10, -1.0)


class SurfacePass(GpuPass):
    kind = "surface"

    def execute(self, node, ctx):
        view_projection, frame_ubo = sample_frame(ctx, node)
        # The colour, then what the sample writes beside it (surface_plan.plan_sample).
        colors = tuple(name for name in node.writes if name != SCENE_DEPTH)
        fb = ctx.framebuffer(depth=SCENE_DEPTH, colors=colors)
        masks = [ctx.texture(name) for name in node.masks]
        # The world's light group (core/light_groups.py) has its background too.
        outputs = ctx.graph.frame.group_outputs
        world_group = None
        if outputs is not None and outputs.world >= 0:
            world_group = group_sample(outputs.world, node.slot)
        with fb.bind():
            fb.clear(color=ctx.background, depth=1.0)  # every attachment: the passes' next
            for name in colors[1:]:
                if name != world_group:
                    ctx.texture(name).clear(format="FLOAT", value=(0.0, 0.0, 0.0, 0.0))
            if shows_world_graph(ctx):
                # Into the colour (and the world's group) alone: the background shader writes
                # one output, and the others of a framebuffer it draws into are left undefined
                # (llvmpipe wrote NaNs there). The frame's own framebuffer is bound again after.
                if len(colors) == 1:
                    draw_background(ctx, view_projection)
                else:
                    for target in filter(None, (colors[0], world_group)):
                        with ctx.framebuffer(colors=(target,)).bind():
                            draw_background(ctx, view_projection)
            if ctx.draws:
                draws = ctx.shaded_draws  # what occlusion culling left
                draw_surfaces(ctx, draws, frame_ubo, shadows=ctx.shadows, masks=masks)
        return fb


class CameraDepthPass(GpuPass):
    kind = "camera_depth"

    def execute(self, node, ctx):
        z = ctx.texture(Z_PASS)
        z.clear(format="FLOAT", value=(BACKGROUND_DEPTH,))
        fb = ctx.framebuffer(depth=SCENE_DEPTH, colors=(Z_PASS,))
        return draw_at_pixel_centres(ctx, fb, CAMERA_DEPTH)


def draw_at_pixel_centres(ctx, fb, variant, draws=None):
    """Every draw with the holdout `variant` (its own hashed alpha kept), or `draws` as they
    are, into `fb`, through the camera's own projection (no jitter, the lens's centre);
    returns `fb`."""
    camera = ctx.camera
    frame_ubo = gpu.types.GPUUniformBuf(
        pack_frame(camera, np.asarray(camera.projection_matrix) @ camera.view_matrix)
    )
    with fb.bind():
        fb.clear(depth=1.0)
        if ctx.draws:
            draw_surfaces(ctx, ctx.depth_draws(variant) if draws is None else draws, frame_ubo)
    return fb


def draw_geometry_buffer(ctx, node, target, depth, *, through_lens=True):
    """Every surface's geometry buffer (GEOMETRY_BUFFER: octahedral view normal, depth,
    object) at `node`'s jitter into `target`, with the depth target `depth`; `through_lens`
    False: the lens's centre. The outlines' input and decoupled shading's."""
    _view_projection, frame_ubo = sample_frame(ctx, node, through_lens=through_lens)
    ctx.texture(target).clear(format="FLOAT", value=GEOMETRY_BACKGROUND)
    fb = ctx.framebuffer(depth=depth, colors=(target,))
    with fb.bind():
        fb.clear(depth=1.0)
        if ctx.draws:
            draw_surfaces(ctx, ctx.depth_draws(GEOMETRY_BUFFER), frame_ubo)
    return fb
