"""The textures and framebuffers one frame renders into, reused while the size holds."""

import gpu

from .errors import LucentError

BACKGROUND_DEPTH = 1.0e10  # what Cycles writes to the Z pass where no surface is hit


class FrameTargets:
    def __init__(self, width: int, height: int, batch: int = 1):
        limit = gpu.capabilities.max_texture_size_get()
        if width > limit or height > limit:
            raise LucentError(
                f"render size {width}x{height} exceeds this GPU's texture limit of {limit} px; "
                "lower the resolution or its percentage"
            )
        self.size = (width, height)
        self.batch = batch
        try:
            # One colour target per sample of an accumulate batch.
            self.sample_colors = [
                gpu.types.GPUTexture(self.size, format="RGBA32F") for _ in range(batch)
            ]
            self.depth = gpu.types.GPUTexture(self.size, format="DEPTH_COMPONENT32F")
            self.accum = gpu.types.GPUTexture(self.size, format="RGBA32F")
            self.depth_out = gpu.types.GPUTexture(self.size, format="R32F")
        except Exception as exc:  # Blender raises a plain Exception when allocation fails
            raise LucentError(
                f"could not allocate GPU buffers for a {width}x{height} render: {exc}"
            ) from exc
        # The depth pass (at pixel centres) writes camera depth into depth_out; the AA samples'
        # camera depth is never read, so their framebuffer has no target for it (the shader's
        # second output is discarded: one R32F write per pixel and sample less).
        self.depth_fb = gpu.types.GPUFrameBuffer(
            depth_slot=self.depth, color_slots=(self.sample_colors[0], self.depth_out)
        )
        self.sample_fbs = [
            gpu.types.GPUFrameBuffer(depth_slot=self.depth, color_slots=(color,))
            for color in self.sample_colors
        ]
        self.accum_fb = gpu.types.GPUFrameBuffer(color_slots=(self.accum,))
