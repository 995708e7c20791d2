"""The outlines' passes (post_plan.py; shaders/post/outline_frag.glsl, twin reference/outline.py):
the surfaces' geometry buffer at the pixel centres from the lens's centre (their depth-only
draws with the GEOMETRY_BUFFER variant: octahedral view normal, depth, object in one texel),
then each pixel's line coverage from it."""

import numpy as np

from ..blocks import gl_matrix
from ..graph.gpu_passes import GpuPass
from ..surface.surface_pass import draw_geometry_buffer
from .post_plan import OUTLINE_DEPTH, OUTLINE_GEOMETRY
from .post_shaders import draw_post


class OutlineGeometryPass(GpuPass):
    kind = "outline_geometry"

    def execute(self, node, ctx):
        return draw_geometry_buffer(ctx, node, OUTLINE_GEOMETRY, OUTLINE_DEPTH, through_lens=False)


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
