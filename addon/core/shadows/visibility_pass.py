"""The GPU side of the shadows looked up once a pixel (visibility_plan.py): an RGBA16F array
kept between frames, a layer per four shadowed lights, each drawn by one full-screen pass
(shaders/shadows/shadow_visibility_frag.glsl) reading the data pass's positions and normals
and the shadow atlas."""

import gpu
import numpy as np

from ..blocks import FRAME, LIGHTS, SHADOW, pack_frame
from ..gpu.fullscreen import fullscreen_vertex_stage
from ..gpu.layer_framebuffer import layer_framebuffer
from ..graph.gpu_passes import GpuPass
from ..shader_sources import join_sources
from ..surface.data_plan import DATA_NORMAL, DATA_POSITION
from .visibility_plan import SHADOW_VISIBILITY, VISIBILITY_FORMAT

VISIBILITY_LIBRARY = (
    "common/guards.glsl",
    "common/hash.glsl",
    "lighting/lights_data.glsl",
    "lighting/lights.glsl",
    "lighting/area_lights.glsl",
    "lighting/area_light_sample.glsl",
    "shadows/shadow_math.glsl",
    "shadows/shadows.glsl",
    "shadows/shadow_visibility_frag.glsl",
)


def visibility_info(shadow_filter: str, pcf_radius: int, turns: int):
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    info.define("LUCENT_SHADOWS", "1")
    info.define(f"LUCENT_SHADOW_FILTER_{shadow_filter}", "1")
    if shadow_filter == "PCF":
        info.define("LUCENT_SHADOW_PCF_RADIUS", str(int(pcf_radius)))
    info.define("LUCENT_VISIBILITY_TURNS", str(int(turns)))
    info.define("LUCENT_SHADOW_TURN", "shadow_turn")
    info.typedef_source(FRAME.typedef() + LIGHTS.typedef() + SHADOW.typedef())
    info.uniform_buf(0, "FrameBlock", "frame_block")  # the sun's cascades: the view depth
    info.uniform_buf(1, "LightBlock", "light_block")
    info.uniform_buf(3, "ShadowBlock", "shadow_block")
    info.push_constant("IVEC4", "layer_lights")  # the light of each channel (-1: none)
    info.sampler(0, "FLOAT_2D_ARRAY", "shadow_atlas")
    info.sampler(1, "FLOAT_2D", "data_normal")
    info.sampler(2, "FLOAT_2D", "data_position")
    info.fragment_out(0, "VEC4", "out_visibility")
    # The turn of the taps (shadows.glsl LUCENT_SHADOW_TURN), a global the lookup loop sets.
    info.fragment_source("float shadow_turn = 0.0;\n" + join_sources(list(VISIBILITY_LIBRARY)))
    return info


class ShadowVisibilityPass(GpuPass):
    kind = "shadow_visibility"

    def __init__(self, renderer):
        super().__init__(renderer)
        self.texture = None
        self._framebuffers = []

    def free(self):
        self.texture = None
        self._framebuffers = []

    def _target(self, width, height, layers):
        texture = self.texture
        if texture is None or (texture.width, texture.height, len(self._framebuffers)) != (
            width,
            height,
            layers,
        ):
            texture = gpu.types.GPUTexture((width, height), layers=layers, format=VISIBILITY_FORMAT)
            self.texture = texture
            self._framebuffers = [layer_framebuffer(None, texture, k) for k in range(layers)]
        return texture

    def execute(self, node, ctx):
        settings = ctx.settings
        texture = self._target(ctx.graph.width, ctx.graph.height, len(node.layer_lights))
        ctx.provide(SHADOW_VISIBILITY, texture)
        shadow_ubo, atlas = ctx.shadows
        shader = self.renderer.shaders.get(
            (
                "shadow_visibility",
                settings.shadow_filter,
                settings.shadow_kernel_radius,
                node.turns,
            ),
            lambda: visibility_info(
                settings.shadow_filter, settings.shadow_kernel_radius, node.turns
            ),
        )
        camera = ctx.camera  # at the pixels' centres, as the data pass
        frame_ubo = gpu.types.GPUUniformBuf(
            pack_frame(camera, np.asarray(camera.projection_matrix) @ camera.view_matrix)
        )
        gpu.state.blend_set("NONE")
        gpu.state.depth_test_set("NONE")
        for lights, fb in zip(node.layer_lights, self._framebuffers, strict=True):
            with fb.bind():
                shader.bind()
                shader.uniform_block("frame_block", frame_ubo)
                shader.uniform_block("light_block", ctx.light_ubo)
                shader.uniform_block("shadow_block", shadow_ubo)
                shader.uniform_sampler("shadow_atlas", atlas)
                shader.uniform_sampler("data_normal", ctx.texture(DATA_NORMAL))
                shader.uniform_sampler("data_position", ctx.texture(DATA_POSITION))
                shader.uniform_int("layer_lights", lights)
                self.renderer.fullscreen_triangle(shader).draw(shader)
            ctx.draw_calls += 1
        return self._framebuffers[-1]
