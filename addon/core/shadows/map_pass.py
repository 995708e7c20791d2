"""The shadow-map pass: renders the layers a ShadowLayout asks for into one R32F array texture
(the shadow atlas, which this pass owns) that the surface shaders read (shadows/shadows.glsl).

The atlas is kept between frames, redraws and final renders: a layer whose matrix and
casters (geometry checksum, transform, alpha) did not change is not drawn again (a
material-only edit, or re-rendering a still, costs nothing; a moved object redraws the
layers that see it).
"""

import gpu
import numpy as np

from ..blocks import INSTANCES, SHADOW_CLEAR, SHADOW_PASS, gl_matrix, pack_shadow_pass
from ..culling import instances_in_view
from ..errors import LucentError
from ..gpu.fullscreen import fullscreen_batch
from ..gpu.layer_framebuffer import layer_framebuffer
from ..graph.gpu_passes import GpuPass
from ..shader_sources import join_sources
from ..surface.draws import instance_blocks
from .caster_alpha import add_alpha_inputs, bind_caster_alpha, caster_alpha, caster_textures
from .map_plan import SHADOW_ATLAS


def shadow_pass_info(alpha_graph=None, instanced=False) -> gpu.types.GPUShaderCreateInfo:
    """The caster shader; with `alpha_graph` (a caster's Principled Alpha, material_ir), one
    that writes the fraction alpha of its texels (caster_alpha.py); `instanced`: opaque
    casters of one mesh in one draw, their matrices from an InstanceBlock."""
    iface = gpu.types.GPUStageInterfaceInfo("lucent_shadow_iface")
    iface.smooth("VEC3", "v_shadow_world")
    info = gpu.types.GPUShaderCreateInfo()
    info.vertex_in(0, "VEC3", "position")
    typedefs = SHADOW_PASS.typedef()
    if instanced:
        info.define("LUCENT_INSTANCED", "1")
        typedefs += INSTANCES.typedef()
        info.uniform_buf(1, "InstanceBlock", "instance_block")
    else:
        info.push_constant("MAT4", "model_matrix")
    library, generated = [], ""
    if alpha_graph is not None:
        library, generated = add_alpha_inputs(info, iface, alpha_graph, "shadows/shadow_alpha.glsl")
    info.vertex_out(iface)
    info.typedef_source(typedefs)
    info.uniform_buf(0, "ShadowPassBlock", "shadow_pass")
    info.fragment_out(0, "FLOAT", "out_distance")
    info.vertex_source(join_sources(["shadows/shadow_depth_vert.glsl"]))
    info.fragment_source(join_sources(library, generated, ["shadows/shadow_depth_frag.glsl"]))
    return info


def shadow_tile_clear_info() -> gpu.types.GPUShaderCreateInfo:
    """A triangle over the viewport at the far plane writing what a cleared map holds."""
    info = gpu.types.GPUShaderCreateInfo()
    info.vertex_in(0, "VEC2", "corner")
    info.define("LUCENT_SHADOW_CLEAR_VALUE", f"{SHADOW_CLEAR:.1e}")
    info.fragment_out(0, "FLOAT", "out_distance")
    info.vertex_source(join_sources(["shadows/shadow_tile_clear_vert.glsl"]))
    info.fragment_source(join_sources(["shadows/shadow_tile_clear_frag.glsl"]))
    return info


def layer_casters(snapshot, layer) -> tuple:
    """The layer's casters its frustum sees (each mesh's bounds where its matrix puts them)."""
    seen = instances_in_view(snapshot, layer.casters, layer.view_projection)
    return tuple(c for c, visible in zip(layer.casters, seen, strict=True) if visible)


def layer_signatures(snapshot, layout, seen) -> list:
    """What each layer of the atlas holds: the atlas's size and empty faces, the layer's
    matrix, and each caster it sees (`seen`: layer_casters) with its geometry, transform
    and alpha. A layer whose signature is unchanged is not drawn again: a moved object
    redraws only the layers that saw or see it, a material-only edit none."""
    shared = layout.page_size
    casters = {}

    def caster(i):
        if i not in casters:
            instance = snapshot.instances[i]
            mesh = snapshot.meshes[instance.mesh_key]
            casters[i] = (
                mesh.checksum,
                instance.matrix_world.tobytes(),
                tuple(
                    caster_alpha(snapshot, instance, slot)
                    for slot, _first, _count in mesh.material_ranges
                ),
            )
        return casters[i]

    return [
        (
            shared,
            layer.tile,
            layer.view_projection.tobytes(),
            layer_seen,
            tuple(map(caster, layer_seen)),
        )
        for layer, layer_seen in zip(layout.layers, seen, strict=True)
    ]


class ShadowMapPass(GpuPass):
    kind = "shadow_map"
    target = SHADOW_ATLAS  # the atlas this pass provides

    def layout(self, ctx):
        """The ShadowLayout-like plan of the layers (page_size, layers, pages)."""
        return ctx.frame.shadows

    def __init__(self, renderer):
        super().__init__(renderer)
        self.atlas = None
        self._depth = None
        self._shape = None
        self._signatures = []  # per layer: what it holds (layer_signatures)
        self._reused = ()  # per layer of this frame: it already holds its maps
        self._seen = []  # per layer of this frame: the casters it sees
        self._clear_batch = None

    def free(self):
        self.atlas = self._depth = self._shape = None
        self._signatures = []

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
            self._signatures = []

    def execute(self, node, ctx):
        layout = self.layout(ctx)
        if node.layer == 0:
            self._ensure(layout.page_size, max(layout.pages, 1))
            self._seen = [layer_casters(ctx.snapshot, layer) for layer in layout.layers]
            signatures = layer_signatures(ctx.snapshot, layout, self._seen)
            held = self._signatures
            self._reused = tuple(k < len(held) and s == held[k] for k, s in enumerate(signatures))
            self._signatures = signatures
        ctx.provide(self.target, self.atlas)
        if self._reused[node.layer]:
            return ctx.skip(node, "the atlas already holds this layer's map")
        layer = layout.layers[node.layer]
        if node.empty_face:
            return ctx.skip(node, "no caster in this face: no tile, reads lit")
        page, x, y, size = layer.tile
        fb = layer_framebuffer(self._depth, self.atlas, page)
        with fb.bind():
            if size == layout.page_size:
                fb.clear(color=(SHADOW_CLEAR, 0, 0, 0), depth=1.0)
            else:  # a tile of the page: the rest of it holds other maps
                gpu.state.viewport_set(x, y, size, size)
                self._clear_tile()
            self._draw_layer(ctx, layer, self._seen[node.layer])
            gpu.state.viewport_set(0, 0, layout.page_size, layout.page_size)
        return fb

    def _clear_tile(self):
        """The viewport's tile to no caster and the far depth (a clear would take the page)."""
        shader = self.renderer.shaders.get(("shadow_tile_clear",), shadow_tile_clear_info)
        if self._clear_batch is None:
            self._clear_batch = fullscreen_batch(shader)
        gpu.state.depth_test_set("ALWAYS")
        gpu.state.depth_mask_set(True)
        shader.bind()
        self._clear_batch.draw(shader)
        gpu.state.depth_test_set("NONE")
        gpu.state.depth_mask_set(False)

    def _caster_shader(self, ctx, alpha, slots):
        """(shader, textures) of a caster's alpha (None: the opaque caster shader)."""
        shader = self.renderer.shaders.get(("shadow_pass", alpha), lambda: shadow_pass_info(alpha))
        return shader, caster_textures(self.renderer, ctx.snapshot, slots)

    def _draw_layer(self, ctx, layer, casters):
        """Draw `casters` (those the layer sees) into its map."""
        snapshot = ctx.snapshot
        meshes = [snapshot.meshes[snapshot.instances[i].mesh_key] for i in casters]
        ubo = gpu.types.GPUUniformBuf(pack_shadow_pass(layer))
        gpu.state.depth_test_set("LESS_EQUAL")
        gpu.state.depth_mask_set(True)
        current = None
        opaque = {}  # (mesh key, slot) -> (batch, [model matrices]): drawn instanced after
        try:
            for caster, mesh in zip(casters, meshes, strict=True):
                instance = snapshot.instances[caster]
                gpu_mesh = self.renderer.meshes.get(mesh)
                model = gl_matrix(instance.matrix_world).tolist()
                for slot, batch, _count in gpu_mesh.batches:
                    alpha, slots = caster_alpha(snapshot, instance, slot)
                    if alpha is None and ctx.settings.instancing:
                        entry = opaque.setdefault((mesh.key, slot), (batch, []))
                        entry[1].append(instance.matrix_world)
                        continue
                    shader, textures = self._caster_shader(ctx, alpha, slots)
                    if shader is not current:
                        shader.bind()
                        shader.uniform_block("shadow_pass", ubo)
                        current = shader
                    shader.uniform_float("model_matrix", model)
                    if alpha is not None:
                        bind_caster_alpha(shader, caster, textures)
                    batch.draw(shader)
                    ctx.draw_calls += 1
            self._draw_instanced(ctx, ubo, opaque.values())
        finally:
            gpu.state.depth_test_set("NONE")
            gpu.state.depth_mask_set(False)

    def _draw_instanced(self, ctx, ubo, groups):
        """Opaque casters, INSTANCES_PER_DRAW of one mesh's slot a draw."""
        if not groups:
            return
        shader = self.renderer.shaders.get(
            ("shadow_pass", None, True), lambda: shadow_pass_info(instanced=True)
        )
        shader.bind()
        shader.uniform_block("shadow_pass", ubo)
        kept = []  # every block until the draws are done: a freed block reads as zeros
        for batch, models in groups:
            models = np.array(models)
            kept.append(instance_blocks(models, np.zeros((len(models), 3, 3))))  # no normals
            for block, count in kept[-1]:
                shader.uniform_block("instance_block", block)
                batch.draw_instanced(shader, instance_start=0, instance_count=count)
                ctx.draw_calls += 1
