"""The gathered depth of field (post_plan.py DofGatherNode; shaders/post/dof_gather_frag.glsl,
twin reference/dof_gather.py): the aperture's points as a small texture (the accumulation's
own stratified points of the lens's shape, core/camera_lens.py), the circles of confusion from
the lens and the camera, the largest the frame can hold from its objects' depths."""

from dataclasses import replace

import numpy as np

from ..camera_lens import aperture_offsets
from ..gpu.textures import float_texture
from ..graph.gpu_passes import GpuPass
from .post_shaders import draw_post, post_info

CORNERS = [(i, j, k) for i in (0, 1) for j in (0, 1) for k in (0, 1)]  # of a bounding box


def dof_pattern(lens, points: int) -> np.ndarray:
    """(points, 2): the aperture's shape at radius 1 (blades, rotation, ratio), stratified."""
    return aperture_offsets(replace(lens, aperture_radius=1.0), points)


def coc_scale(lens, camera, width: int) -> float:
    """Pixels of circle of confusion per unit of (1/d - 1/z) (orthographic: of z/d - 1):
    the aperture's radius times the projection's focal length in pixels."""
    focal_px = 0.5 * width * float(np.asarray(camera.projection_matrix)[0, 0])
    return lens.aperture_radius * focal_px


def largest_coc(snapshot, camera, lens, scale, limit) -> float:
    """The largest |circle of confusion| of the frame, from its objects' bounding boxes (and
    the world behind them, at infinity), at most `limit`; at least one pixel."""
    depths = [np.inf]
    view = np.asarray(camera.view_matrix, np.float64)
    for instance in snapshot.instances:
        mesh = snapshot.meshes[instance.mesh_key]
        box = np.stack([mesh.bounds_min, mesh.bounds_max])
        corners = np.array([[*(box[k, axis] for axis, k in enumerate(c)), 1.0] for c in CORNERS])
        z = -(corners @ (view @ instance.matrix_world).T)[:, 2]
        depths += [max(float(z.min()), 1e-4), float(z.max())]
    depths = np.asarray(depths)
    if camera.is_orthographic:
        c = scale * np.abs(np.where(np.isfinite(depths), depths / lens.focus_distance, 0.0) - 1.0)
        c = np.where(np.isfinite(depths), c, limit)
    else:
        c = scale * np.abs(1.0 / lens.focus_distance - 1.0 / depths)
    return float(np.clip(c.max(), 1.0, limit))


class DofGatherPass(GpuPass):
    kind = "dof_gather"

    def __init__(self, renderer):
        super().__init__(renderer)
        self._pattern = (None, None)  # (lens shape and points, its texture)

    def free(self):
        self._pattern = (None, None)

    def _pattern_texture(self, lens, points):
        key = (lens.blades, lens.rotation, lens.ratio, points)
        if self._pattern[0] != key:
            data = np.zeros((1, points, 4), np.float32)
            data[0, :, :2] = dof_pattern(lens, points)
            self._pattern = (key, float_texture(data))
        return self._pattern[1]

    def execute(self, node, ctx):
        lens, options, graph = node.lens, node.options, ctx.graph
        scale = coc_scale(lens, ctx.camera, graph.width)
        radius = largest_coc(ctx.snapshot, ctx.camera, lens, scale, options.max_size)
        pattern = self._pattern_texture(lens, options.points)

        def bind(shader):
            ortho = float(ctx.camera.is_orthographic)
            shader.uniform_float("dof_params", (scale, lens.focus_distance, ortho, radius))
            shape = (float(lens.blades), lens.rotation, lens.ratio, float(options.points))
            shader.uniform_float("dof_shape", shape)
            shader.uniform_sampler("frame_color", ctx.texture(node.reads[0]))
            shader.uniform_sampler("frame_depth", ctx.texture(node.reads[1]))
            shader.uniform_sampler("dof_pattern", pattern)

        ctx.dof_radius = radius
        return draw_post(
            self,
            ctx,
            node,
            ("dof_gather",),
            lambda: post_info(
                "dof_gather_frag.glsl",
                ["frame_color", "frame_depth", "dof_pattern"],
                push=[("VEC4", "dof_params"), ("VEC4", "dof_shape")],
            ),
            bind,
        )
