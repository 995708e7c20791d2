"""The data passes' GPU pass (data_plan.py): every surface once with the DATA_BUFFER variant
(its hashed alpha kept, as the depth passes keep it), at pixel centres."""

from ..graph.gpu_passes import GpuPass
from ..variant import DATA_BUFFER
from .data_plan import DATA_NORMAL, DATA_POSITION
from .surface_pass import draw_at_pixel_centres
from .surface_plan import SCENE_DEPTH


class DataPass(GpuPass):
    kind = "data_passes"

    def execute(self, node, ctx):
        for name in (DATA_NORMAL, DATA_POSITION):
            ctx.texture(name).clear(format="FLOAT", value=(0.0, 0.0, 0.0, 0.0))
        fb = ctx.framebuffer(depth=SCENE_DEPTH, colors=(DATA_NORMAL, DATA_POSITION))
        return draw_at_pixel_centres(ctx, fb, DATA_BUFFER)
