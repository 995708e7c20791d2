"""The world seen behind the scene: its graph evaluated along each pixel's camera ray (this AA
sample's), exactly as Cycles' camera rays read the Environment Texture (unfiltered at each
sample; the samples average them)."""

import gpu
import numpy as np

from ..blocks import gl_matrix
from .world_shader import world_color_info


def shows_world_graph(ctx) -> bool:
    """Whether camera rays see the world's graph (not a transparent film, not hidden)."""
    world = ctx.snapshot.world
    return world.graph is not None and world.camera_visible and not ctx.settings.film_transparent


def draw_background(ctx, view_projection):
    """The world graph into the bound framebuffer, without depth (drawn before the surfaces)."""
    world = ctx.snapshot.world
    textures = [ctx.renderer.textures.get(ctx.snapshot.textures[k]) for k in world.texture_slots]
    shader = ctx.renderer.shaders.get(
        ("world_background", world.graph, len(textures)),
        lambda: world_color_info(world.graph, len(textures), bake=False),
    )
    gpu.state.depth_test_set("NONE")
    gpu.state.depth_mask_set(False)
    gpu.state.blend_set("NONE")
    shader.bind()
    shader.uniform_float(
        "world_viewport", (0.0, 0.0, float(ctx.graph.width), float(ctx.graph.height))
    )
    shader.uniform_float("world_ray_matrix", gl_matrix(np.linalg.inv(view_projection)).tolist())
    shader.uniform_float("world_background_blur", float(world.background_blur))
    for slot, texture in enumerate(textures):
        shader.uniform_sampler(f"material_texture_{slot}", texture)
    ctx.renderer.fullscreen_triangle(shader).draw(shader)
    ctx.draw_calls += 1
