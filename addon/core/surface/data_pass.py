"""The data passes' GPU pass (data_plan.py): every surface once with the DATA_BUFFER variant
(its hashed alpha kept, as the depth passes keep it), a normal-mapped or bumped one with its
own material and the shading normal (draws.data_draws), at pixel centres; where Environment is
asked for, the world drawn first into its target, which the surfaces then cover with zero."""

import numpy as np

from ..graph.gpu_passes import GpuPass
from ..variant import DATA_BUFFER
from ..world.background import draw_background
from .data_plan import DATA_ENVIRONMENT
from .draws import data_draws
from .surface_pass import draw_at_pixel_centres
from .surface_plan import SCENE_DEPTH


class DataPass(GpuPass):
    kind = "data_passes"

    def execute(self, node, ctx):
        # Its own targets (the frame's other read-back targets are other passes').
        outputs = tuple(name for name in node.writes if name != SCENE_DEPTH)
        for name in outputs:
            ctx.texture(name).clear(format="FLOAT", value=(0.0, 0.0, 0.0, 0.0))
        if DATA_ENVIRONMENT in outputs:
            self._environment(ctx)
        fb = ctx.framebuffer(depth=SCENE_DEPTH, colors=outputs)
        # Normal-mapped and bumped surfaces with their shading normal (draws.data_draws).
        return draw_at_pixel_centres(ctx, fb, DATA_BUFFER, data_draws(self.renderer, ctx.draws))

    def _environment(self, ctx):
        """The world camera rays see at pixel centres (whatever the film's transparency)."""
        world = ctx.snapshot.world
        if not world.camera_visible:
            return  # hidden from camera rays: no environment, as Cycles'
        if world.graph is None:
            color = (*np.asarray(ctx.snapshot.world_color, np.float32)[:3], 1.0)
            ctx.texture(DATA_ENVIRONMENT).clear(format="FLOAT", value=color)
            return
        camera = ctx.camera
        view_projection = np.asarray(camera.projection_matrix) @ camera.view_matrix
        with ctx.framebuffer(colors=(DATA_ENVIRONMENT,)).bind():
            draw_background(ctx, view_projection)
