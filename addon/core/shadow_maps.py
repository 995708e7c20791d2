"""Shadow-map passes: render the layers a ShadowLayout asks for into one R32F array texture,
and pack the block the surface shaders read (shaders/shadows.glsl).

The atlas is kept between frames, redraws and final renders: when neither the layers'
matrices nor any caster (geometry checksum or transform) changed, no shadow pass runs (a
material-only edit, or re-rendering a still, costs nothing).
"""

import gpu
import numpy as np

from .culling import visible_mask
from .errors import LucentError
from .light_block import MAX_LIGHTS
from .shader_library import join_sources
from .shadow_layout import MAX_SHADOW_LAYERS

SHADOW_CLEAR = 1.0e30  # shadows.glsl LUCENT_SHADOW_CLEAR: no caster, lit

SHADOW_TYPEDEF = f"""struct ShadowBlock {{
  mat4 layer_matrix[{MAX_SHADOW_LAYERS}];
  vec4 layer_origin[{MAX_SHADOW_LAYERS}]; /* w: 1 perspective, 0 orthographic */
  vec4 layer_axis[{MAX_SHADOW_LAYERS}];   /* w: texel world size (at distance 1 if perspective) */
  vec4 light_layers[{MAX_LIGHTS}];        /* x first layer (-1 none), y count, z light radius */
  vec4 cascade_far[{MAX_LIGHTS}];         /* sun cascades: each one's far view depth */
  vec4 bias;                              /* x constant, y slope, z normal offset (texels), w size */
  vec4 filter_params;                     /* x kernel radius (texels) */
}};
"""

PASS_TYPEDEF = """struct ShadowPassBlock {
  mat4 view_projection;
  vec4 origin; /* w: 1 perspective, 0 orthographic */
  vec4 axis;
};
"""


def shadow_pass_info() -> gpu.types.GPUShaderCreateInfo:
    iface = gpu.types.GPUStageInterfaceInfo("lucent_shadow_iface")
    iface.smooth("VEC3", "v_shadow_world")
    info = gpu.types.GPUShaderCreateInfo()
    info.vertex_in(0, "VEC3", "position")
    info.vertex_out(iface)
    info.push_constant("MAT4", "model_matrix")
    info.typedef_source(PASS_TYPEDEF)
    info.uniform_buf(0, "ShadowPassBlock", "shadow_pass")
    info.fragment_out(0, "FLOAT", "out_distance")
    info.vertex_source(join_sources(["shadow_depth_vert.glsl"]))
    info.fragment_source(join_sources(["shadow_depth_frag.glsl"]))
    return info


def _gl(m):
    return np.asarray(m, dtype=np.float32).T.ravel()


def pack_shadow_block(layout, lights, settings) -> np.ndarray:
    n = MAX_SHADOW_LAYERS
    matrices = np.zeros((n, 16), np.float32)
    origins = np.zeros((n, 4), np.float32)
    axes = np.zeros((n, 4), np.float32)
    for i, layer in enumerate(layout.layers):
        matrices[i] = _gl(layer.view_projection)
        origins[i] = (*layer.origin, 1.0 if layer.perspective else 0.0)
        axes[i] = (*layer.axis, layer.texel_scale)
    light_layers = np.zeros((MAX_LIGHTS, 4), np.float32)
    light_layers[:, 0] = -1.0
    for light_index, first in layout.first_layer.items():
        light = lights[light_index]
        radius = light.angular_radius if light.kind == "SUN" else light.radius
        light_layers[light_index, :3] = (first, layout.layer_count[light_index], radius)
    cascade_far = np.full((MAX_LIGHTS, 4), 1.0e30, np.float32)
    for light_index, (far, _empty) in layout.cascade_far.items():
        cascade_far[light_index, : len(far)] = far
    bias = np.array(
        [
            settings.shadow_bias_constant,
            settings.shadow_bias_slope,
            settings.shadow_normal_offset,
            layout.size,
        ],
        np.float32,
    )
    filter_params = np.array([settings.shadow_kernel_radius, 0, 0, 0], np.float32)
    return np.concatenate(
        [
            matrices.ravel(),
            origins.ravel(),
            axes.ravel(),
            light_layers.ravel(),
            cascade_far.ravel(),
            bias,
            filter_params,
        ]
    )


class ShadowMaps:
    def __init__(self):
        self.atlas = None
        self._depth = None
        self._shape = None
        self._signature = None

    def free(self):
        self.atlas = self._depth = self._shape = self._signature = None

    def _ensure(self, size, layers):
        if self._shape != (size, layers):
            self.atlas = self._depth = None
            try:
                self.atlas = gpu.types.GPUTexture((size, size), layers=layers, format="R32F")
                self._depth = gpu.types.GPUTexture((size, size), format="DEPTH_COMPONENT32F")
            except Exception as exc:
                raise LucentError(
                    f"could not allocate {layers} shadow maps of {size}x{size}: {exc}"
                ) from exc
            self._shape = (size, layers)
            self._signature = None

    def update(self, renderer, snapshot, layout, timer) -> int:
        """Render the layout's layers unless the atlas already holds them; returns the number
        of shadow passes run (0 when reused)."""
        casters = sorted({c for layer in layout.layers for c in layer.casters})
        signature = (
            layout.size,
            tuple(layer.view_projection.tobytes() for layer in layout.layers),
            tuple(sorted(layout.skipped_faces.items())),
            tuple(layer.casters for layer in layout.layers),
            tuple(
                (
                    snapshot.meshes[snapshot.instances[i].mesh_key].checksum,
                    snapshot.instances[i].matrix_world.tobytes(),
                )
                for i in casters
            ),
        )
        self._ensure(layout.size, max(len(layout.layers), 1))
        if signature == self._signature:
            return 0
        shader = renderer.shaders.get(("shadow_pass", ()), shadow_pass_info)
        skipped = {(light, face) for light, faces in layout.skipped_faces.items() for face in faces}
        passes = 0
        for index, layer in enumerate(layout.layers):
            first = layout.first_layer[layer.light_index]
            fb = gpu.types.GPUFrameBuffer(
                depth_slot=self._depth, color_slots=({"texture": self.atlas, "layer": index},)
            )
            if (layer.light_index, index - first) in skipped:
                with fb.bind():
                    fb.clear(color=(SHADOW_CLEAR, 0, 0, 0), depth=1.0)
                continue
            timer.run(
                f"shadow[{index}]",
                fb,
                lambda f, layer=layer: self._draw_layer(
                    renderer, shader, snapshot, layer.casters, layer, f
                ),
            )
            passes += 1
        self._signature = signature
        return passes

    def _draw_layer(self, renderer, shader, snapshot, casters, layer, framebuffer):
        framebuffer.clear(color=(SHADOW_CLEAR, 0, 0, 0), depth=1.0)
        meshes = [snapshot.meshes[snapshot.instances[i].mesh_key] for i in casters]
        seen = visible_mask(
            np.array([m.bounds_min for m in meshes]),
            np.array([m.bounds_max for m in meshes]),
            np.array([snapshot.instances[i].matrix_world for i in casters]),
            layer.view_projection,
        )
        block = np.concatenate(
            [
                _gl(layer.view_projection),
                np.array([*layer.origin, 1.0 if layer.perspective else 0.0], np.float32),
                np.array([*layer.axis, 0.0], np.float32),
            ]
        )
        ubo = gpu.types.GPUUniformBuf(block)
        gpu.state.depth_test_set("LESS_EQUAL")
        gpu.state.depth_mask_set(True)
        try:
            shader.bind()
            shader.uniform_block("shadow_pass", ubo)
            for caster, mesh, visible in zip(casters, meshes, seen, strict=True):
                if not visible:
                    continue
                gpu_mesh = renderer.meshes.get(mesh)
                model = _gl(snapshot.instances[caster].matrix_world).tolist()
                shader.uniform_float("model_matrix", model)
                for _slot, batch, _count in gpu_mesh.batches:
                    batch.draw(shader)
        finally:
            gpu.state.depth_test_set("NONE")
            gpu.state.depth_mask_set(False)
