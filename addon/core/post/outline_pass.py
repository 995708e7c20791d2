"""The outlines' passes (post_plan.py; shaders/post/outline_frag.glsl, twin reference/outline.py):
the surfaces' geometry buffer at the pixel centres from the lens's centre (their depth-only
draws with the GEOMETRY_BUFFER variant: octahedral view normal, depth, object in one texel),
then each pixel's line coverage from it."""

import numpy as np

from ..blocks import gl_matrix
from ..graph.gpu_passes import GpuPass
from ..surface.draws import draw_surfaces
from ..surface.sample_camera import sample_frame
from ..variant import GEOMETRY_BUFFER
from .post_plan import OUTLINE_DEPTH, OUTLINE_GEOMETRY
from .post_shaders import draw_post

# What the geometry buffer holds where no surface is: no normal, far (reference/outline.py
# BACKGROUND_DEPTH), no object.
BACKGROUND = (0.0, 0.0, 1.0e10, -1.0)


class OutlineGeometryPass(GpuPass):
    kind = "outline_geometry"

    def execute(self, node, ctx):
        _view_projection, frame_ubo = sample_frame(ctx, node, through_lens=False)
        ctx.texture(OUTLINE_GEOMETRY).clear(format="FLOAT", value=BACKGROUND)
        fb = ctx.framebuffer(depth=OUTLINE_DEPTH, colors=(OUTLINE_GEOMETRY,))
        with fb.bind():
            fb.clear(depth=1.0)
            draw_surfaces(ctx, ctx.depth_draws(GEOMETRY_BUFFER), frame_ubo)
        return fb


def outline_defines(options) -> list:
    flags = (("OBJECTS", options.objects), ("DEPTH", options.depth), ("CREASES", options.creases))
    return [(f"LUCENT_OUTLINE_{name}", "1") for name, on in flags if on]


class OutlinePass(GpuPass):
    kind = "outline"

    def execute(self, node, ctx):
        options, camera = node.options, ctx.camera
        defines = outline_defines(options)
        inverse = np.linalg.inv(np.asarray(camera.projection_matrix, np.float64))

        def bind(shader):
            if options.depth:  # only the depth test reconstructs points
                shader.uniform_float("inverse_projection", gl_matrix(inverse).tolist())
            params = (
                options.width,
                float(np.cos(options.crease_angle)),
                options.depth_threshold,
                float(camera.is_orthographic),
            )
            shader.uniform_float("outline_params", params)

        return draw_post(
            self,
            ctx,
            node,
            "outline_frag.glsl",
            samplers=("geometry",),
            defines=defines,
            push=(("MAT4", "inverse_projection"), ("VEC4", "outline_params")),
            out=("FLOAT", "out_mask"),
            bind=bind,
        )
