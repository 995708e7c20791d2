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


def draw_post(
    gpu_pass,
    ctx,
    node,
    main,
    *,
    samplers=("source",),
    textures=(),
    defines=(),
    push=(),
    out=("VEC4", "out_color"),
    libraries=(),
    bind=None,
):
    """Draw shaders/post/`main` over `node`'s target writes[0] (its own size); returns the
    framebuffer. `samplers` name the node's first reads, in order; `textures`: (name, texture)
    for samplers after them that are not the graph's; `bind(shader)`: the other uniforms. The
    shader is made once per description (post_info's arguments are its cache key)."""
    renderer = gpu_pass.renderer
    names = (*samplers, *(name for name, _texture in textures))
    key = (main, names, tuple(defines), tuple(push), tuple(out), tuple(libraries))
    shader = renderer.shaders.get(
        key,
        lambda: post_info(main, names, defines=defines, push=push, out=out, libraries=libraries),
    )
    target = node.writes[0]
    texture = ctx.texture(target)
    fb = ctx.framebuffer(colors=(target,))
    with fb.bind():
        gpu.state.viewport_set(0, 0, texture.width, texture.height)
        gpu.state.depth_test_set("NONE")
        gpu.state.blend_set("NONE")
        shader.bind()
        for name, read in zip(samplers, node.reads[: len(samplers)], strict=True):
            shader.uniform_sampler(name, ctx.texture(read))
        for name, bound in textures:
            shader.uniform_sampler(name, bound)
        if bind is not None:
            bind(shader)
        renderer.fullscreen_triangle(shader).draw(shader)
    ctx.draw_calls += 1
    return fb
