"""The textures and framebuffers one frame renders into, reused while the size holds."""

import gpu

from .errors import LucentError

BACKGROUND_DEPTH = 1.0e10  # what Cycles writes to the Z pass where no surface is hit


class FrameTargets:
    def __init__(self, width: int, height: int):
        limit = gpu.capabilities.max_texture_size_get()
        if width > limit or height > limit:
            raise LucentError(
                f"render size {width}x{height} exceeds this GPU's texture limit of {limit} px; "
                "lower the resolution or its percentage"
            )
        self.size = (width, height)
        try:
            self.sample_color = gpu.types.GPUTexture(self.size, format="RGBA32F")
            self.sample_view_depth = gpu.types.GPUTexture(self.size, format="R32F")
            self.depth = gpu.types.GPUTexture(self.size, format="DEPTH_COMPONENT32F")
            self.accum = gpu.types.GPUTexture(self.size, format="RGBA32F")
            self.depth_out = gpu.types.GPUTexture(self.size, format="R32F")
        except Exception as exc:  # Blender raises a plain Exception when allocation fails
            raise LucentError(
                f"could not allocate GPU buffers for a {width}x{height} render: {exc}"
            ) from exc
        # The depth pass (at pixel centres) writes camera depth into depth_out; the AA samples
        # write theirs into a scratch target.
        self.depth_fb = gpu.types.GPUFrameBuffer(
            depth_slot=self.depth, color_slots=(self.sample_color, self.depth_out)
        )
        self.sample_fb = gpu.types.GPUFrameBuffer(
            depth_slot=self.depth, color_slots=(self.sample_color, self.sample_view_depth)
        )
        self.accum_fb = gpu.types.GPUFrameBuffer(color_slots=(self.accum,))
