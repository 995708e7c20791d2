"""The post passes' shaders (shaders/post/): each a full-screen fragment stage over whole
targets, with the clamped lookups of post_sampling.glsl."""

import gpu

from ..gpu.fullscreen import fullscreen_vertex_stage
from ..shader_sources import join_sources


def post_info(main, samplers, *, defines=(), push=(), out=("VEC4", "out_color"), libraries=()):
    """`main` (a file of shaders/post/), its samplers (FLOAT_2D, in unit order), its defines
    ((name, value) pairs), push constants ((type, name) pairs) and further shaders/ files."""
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    for name, value in defines:
        info.define(name, value)
    for kind, name in push:
        info.push_constant(kind, name)
    for unit, name in enumerate(samplers):
        info.sampler(unit, "FLOAT_2D", name)
    info.fragment_out(0, *out)
    info.fragment_source(
        join_sources(["common/guards.glsl", "post/post_sampling.glsl", *libraries, f"post/{main}"])
    )
    return info


def draw_post(gpu_pass, ctx, node, key, make_info, bind):
    """Draw `node`'s shader over its target writes[0] (its own size), `bind(shader)` setting
    the uniforms; returns the framebuffer."""
    renderer = gpu_pass.renderer
    target = node.writes[0]
    texture = ctx.texture(target)
    shader = renderer.shaders.get(key, make_info)
    fb = ctx.framebuffer(colors=(target,))
    with fb.bind():
        gpu.state.viewport_set(0, 0, texture.width, texture.height)
        gpu.state.depth_test_set("NONE")
        gpu.state.blend_set("NONE")
        shader.bind()
        bind(shader)
        renderer.fullscreen_triangle(shader).draw(shader)
    ctx.draw_calls += 1
    return fb
