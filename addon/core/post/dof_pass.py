"""The gathered depth of field (post_plan.py DofTilesNode, DofGatherNode;
shaders/post/dof_coc.glsl, dof_tiles_frag.glsl, dof_gather_frag.glsl; twin
reference/dof_gather.py): the largest circles of confusion of the tiles and their
neighbourhoods, then the gather, its aperture's points the accumulation's own stratified
points of the lens's shape (core/camera_lens.py)."""

from dataclasses import replace

import numpy as np

from ..camera_lens import aperture_offsets
from ..gpu.textures import float_texture
from ..graph.gpu_passes import GpuPass
from .post_shaders import draw_post


def dof_pattern(lens, points: int) -> np.ndarray:
    """(points, 2): the aperture's shape at radius 1 (blades, rotation, ratio), stratified."""
    return aperture_offsets(replace(lens, aperture_radius=1.0), points)


def coc_scale(lens, camera, width: int) -> float:
    """Pixels of circle of confusion per unit of (1/d - 1/z) (orthographic: of z/d - 1):
    the aperture's radius times the projection's focal length in pixels."""
    focal_px = 0.5 * width * float(np.asarray(camera.projection_matrix)[0, 0])
    return lens.aperture_radius * focal_px


def bind_lens(shader, ctx, lens, options, with_shape=True):
    """dof_coc.glsl's uniforms (the shape's only where the shader reads it)."""
    scale = coc_scale(lens, ctx.camera, ctx.graph.width)
    ortho = float(ctx.camera.is_orthographic)
    shader.uniform_float("dof_params", (scale, lens.focus_distance, ortho, options.max_size))
    if with_shape:
        shape = (float(lens.blades), lens.rotation, lens.ratio, float(options.points))
        shader.uniform_float("dof_shape", shape)


def _defines(options):
    return [("LUCENT_DOF_TILE", str(int(options.max_size)))]


_PUSH = (("VEC4", "dof_params"), ("VEC4", "dof_shape"))
_LIBRARY = ("post/dof_coc.glsl",)


class DofNearDepthPass(GpuPass):
    kind = "dof_near_depth"

    def execute(self, node, ctx):
        return draw_post(self, ctx, node, "dof_near_depth_frag.glsl", out=("FLOAT", "out_depth"))


class DofTilesPass(GpuPass):
    kind = "dof_tiles"

    def execute(self, node, ctx):
        defines = _defines(node.options)
        if not node.neighbors:
            defines.append(("LUCENT_TILE_MAX", "1"))

        def bind(shader):
            if not node.neighbors:
                bind_lens(shader, ctx, node.lens, node.options, with_shape=False)

        return draw_post(
            self,
            ctx,
            node,
            "dof_tiles_frag.glsl",
            defines=defines,
            push=_PUSH,
            libraries=_LIBRARY,
            bind=bind,
        )


class DofGatherPass(GpuPass):
    kind = "dof_gather"

    def __init__(self, renderer):
        super().__init__(renderer)
        self._pattern = (None, None)  # (lens shape and points, its texture)

    def free(self):
        self._pattern = (None, None)

    def _pattern_texture(self, lens, points):
        """The points on the unit shape (made again only when the lens's shape or the points
        change)."""
        key = (lens.blades, lens.rotation, lens.ratio, points)
        if self._pattern[0] != key:
            data = np.zeros((1, points, 4), np.float32)
            data[0, :, :2] = dof_pattern(lens, points)
            self._pattern = (key, float_texture(data))
        return self._pattern[1]

    def execute(self, node, ctx):
        return draw_post(
            self,
            ctx,
            node,
            "dof_gather_frag.glsl",
            samplers=("frame_color", "frame_depth", "dof_neighbors"),
            textures=(("dof_pattern", self._pattern_texture(node.lens, node.options.points)),),
            defines=_defines(node.options),
            push=_PUSH,
            libraries=_LIBRARY,
            bind=lambda shader: bind_lens(shader, ctx, node.lens, node.options),
        )
