"""The world-light pass: the maps surfaces read (shaders/lighting/world_light.glsl), made from
the world's bake (world_bake.py: the renderer bakes it before planning, a sun taken out of
it), once per environment:
- the specular atlas: with World Lobe Samples, the bake's mip chain (box means), which each
  glossy lobe samples; for the split sum (0 samples), level 0 the bake (a mirror), level k
  the GGX prefilter at roughness
  k / (WORLD_SPECULAR_LEVELS - 1), each half the size of the one above (mip_chain.py's layout),
  rendered on the GPU from the bake's mip chain;
- the irradiance map: the exact cosine convolution of the bake averaged down to 128 x 64
  (world_bake.COARSE_SIZE; reference/world_light.py, float64), 64 x 32 texels.
Kept until the bake changes, so a warm frame only binds them."""

import gpu
import numpy as np

from ...reference.world_light import (
    WORLD_SPECULAR_LEVELS,
    irradiance_map,
)
from ..gpu.readback import read_texture
from ..gpu.textures import float_texture
from ..graph.gpu_passes import GpuPass
from ..mip_chain import atlas_shape, box_levels, level_origin, pack_atlas
from .world_nodes import WORLD_IRRADIANCE, WORLD_SPECULAR
from .world_shader import PREFILTER_SAMPLES, prefilter_info

IRRADIANCE_SIZE = (64, 32)
# The wide lobes' exact sums: level k of the atlas from every texel of this level of the
# bake's mip chain (texels about a quarter of the lobe's width: alpha 0.36 / 0.64 / 1 over
# 128 x 64 / 64 x 32 / 32 x 16 texels); the narrower levels are importance-sampled.
PREFILTER_SOURCE_LEVELS = {2: 2, 3: 2, 4: 3, 5: 4}


def _with_alpha(rgb):
    return np.concatenate([rgb, np.ones((*rgb.shape[:2], 1))], axis=2)


class WorldLightPass(GpuPass):
    kind = "world_light"

    def __init__(self, renderer):
        super().__init__(renderer)
        self._key = None
        self._maps = None  # (irradiance texture, specular atlas texture)
        self._fb = None  # the split sum's levels are drawn into the atlas through it
        self.bake_count = 0  # how many times the maps were made (tests, stats)
        self.irradiance = self.specular_atlas = None  # the last maps, in NumPy

    def free(self):
        self._key = self._maps = self._fb = None

    def execute(self, node, ctx):
        bake = ctx.renderer.world_bake
        cached = bake.key == self._key
        if not cached:
            self._maps = None
            self._maps = self._make(bake, ctx)
            self._key = bake.key
            self.bake_count += 1
        ctx.provide(WORLD_IRRADIANCE, self._maps[0])
        ctx.provide(WORLD_SPECULAR, self._maps[1])
        if cached:
            return ctx.skip(node, "the world has not changed")
        return self._fb

    def _make(self, bake, ctx):
        radiance = bake.radiance
        height, width = radiance.shape[:2]
        irradiance = irradiance_map(bake.coarse_radiance(), *IRRADIANCE_SIZE)
        self.irradiance = irradiance
        rgba = _with_alpha(radiance)
        source = float_texture(pack_atlas(box_levels(rgba), np.float32))
        if ctx.frame.world_lobe_samples > 0:
            # The lobes sample the bake's mip chain themselves: no prefiltered levels (the
            # framebuffer is the executor's to wait on when it times the pass).
            self.specular_atlas = None
            self._fb = gpu.types.GPUFrameBuffer(color_slots=(source,))
            return float_texture(_with_alpha(irradiance)), source
        # The split sum: the bake at level 0 of the atlas, its prefiltered levels beside it.
        rows, columns = atlas_shape(width, height)
        level0 = np.zeros((rows, columns, 4))
        level0[:height, :width] = rgba
        atlas = float_texture(level0)
        self._fb = fb = gpu.types.GPUFrameBuffer(color_slots=(atlas,))
        prefilter = ctx.renderer.shaders.get(("world_prefilter",), prefilter_info)
        with fb.bind():
            gpu.state.blend_set("NONE")
            prefilter.bind()
            prefilter.uniform_sampler("world_radiance", source)
            prefilter.uniform_int("world_samples", PREFILTER_SAMPLES)
            for k in range(1, WORLD_SPECULAR_LEVELS):
                x, y = level_origin(width, height, k)
                w, h = width >> k, height >> k
                gpu.state.viewport_set(x, y, w, h)
                prefilter.uniform_float("world_viewport", (float(x), float(y), float(w), float(h)))
                prefilter.uniform_float("world_roughness", k / (WORLD_SPECULAR_LEVELS - 1))
                prefilter.uniform_int("world_source_level", PREFILTER_SOURCE_LEVELS.get(k, -1))
                ctx.renderer.fullscreen_triangle(prefilter).draw(prefilter)
            gpu.state.viewport_set(0, 0, columns, rows)
        ctx.draw_calls += WORLD_SPECULAR_LEVELS
        # Kept in NumPy (3 MB) for the tests and the report: what the surfaces read.
        self.specular_atlas = read_texture(atlas, 4)[..., :3]
        return float_texture(_with_alpha(irradiance)), atlas
