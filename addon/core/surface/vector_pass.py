"""Blender's Vector pass (data_plan.py, core/passes.py): every surface's instances at pixel
centres with where they are a frame before and after (the motion buffer's shader,
post/motion_pass.py, with LUCENT_VECTOR_PASS). The velocity's view-projections are the whole
frame's; a tile crops them as its own projection crops the frame's."""

import numpy as np

from ..graph.gpu_passes import GpuPass
from ..post.motion_pass import draw_moving_surfaces, motion_buffer_info
from .data_plan import DATA_VECTOR
from .surface_plan import SCENE_DEPTH


class VectorPass(GpuPass):
    kind = "vector_pass"

    def execute(self, node, ctx):
        camera = ctx.camera
        view = np.asarray(camera.view_matrix, np.float64)
        projection = np.asarray(camera.projection_matrix, np.float64)
        crop = None
        if camera.frame_projection is not None:
            crop = projection @ np.linalg.inv(np.asarray(camera.frame_projection, np.float64))
        ctx.texture(DATA_VECTOR).clear(format="FLOAT", value=(0.0, 0.0, 0.0, 0.0))
        shader = self.renderer.shaders.get(("vector_pass",), lambda: motion_buffer_info(True))
        fb = ctx.framebuffer(depth=SCENE_DEPTH, colors=(DATA_VECTOR,))
        with fb.bind():
            fb.clear(depth=1.0)
            draw_moving_surfaces(ctx, shader, node.velocity, view, projection, crop)
        return fb
