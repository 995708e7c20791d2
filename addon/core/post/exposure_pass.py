"""The exposure meter (post_plan.py; shaders/post/exposure_meter_frag.glsl): the frame's
log luminance in 4 x 4 blocks, read back (1/16 of the frame's pixels, two floats each) and
reduced with NumPy to the frame's exposure (reference/exposure.py metered_ev), which the
composite applies. From the frame alone: a still frame's exposure is deterministic and an
animation's frames are independent of each other (a farm's split range equals one run)."""

from ...reference.exposure import metered_ev
from ..gpu.readback import read_texture
from ..graph.gpu_passes import GpuPass
from .post_shaders import draw_post


class ExposureMeterPass(GpuPass):
    kind = "exposure_meter"

    def execute(self, node, ctx):
        fb = draw_post(
            self,
            ctx,
            node,
            "exposure_meter_frag.glsl",
            samplers=("frame_color",),
            out=("VEC2", "out_meter"),
        )
        meter = read_texture(ctx.texture(node.writes[0]), 2).astype("float64")
        ctx.exposure_ev = metered_ev(meter[..., 0], meter[..., 1], node.options)
        return fb
