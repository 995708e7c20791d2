"""The one renderer behind F12, batch renders and the viewport: plans a frame graph and runs it.

It owns what outlives a frame: the shader, mesh and texture caches, the target pool and one
instance of each GPU pass a frame has needed. `free()` releases all of it and must run while
Blender's GPU backend exists (engine.unregister does it at exit).
"""

import importlib
import time
from dataclasses import dataclass, field, replace

from .gpu.fullscreen import fullscreen_batch
from .gpu.meshes import GpuMeshCache
from .gpu.readback import read_texture
from .gpu.shader_cache import ShaderCache
from .gpu.textures import (
    GpuTextureCache,
    float_texture,
    make_ggx_tables,
    make_metal_albedo_table,
)
from .graph.executor import FrameContext, execute
from .graph.gpu_passes import load_passes
from .graph.targets import TargetPool
from .level_of_detail import LevelsOfDetail
from .plan import plan_frame, texture_levels
from .post.post_plan import POST_INPUT, plan_post_graph
from .world.world_bake import WorldBake


@dataclass
class FrameOutput:
    graph: object
    context: FrameContext
    stats: dict = field(default_factory=dict)
    cancelled: bool = False  # should_stop() said so before every sample was drawn

    @property
    def plan(self):
        return self.graph.frame

    @property
    def color_texture(self):
        return self.context.texture(self.graph.color_output)

    def read_color(self):
        return read_texture(self.color_texture, 4)

    def read_depth(self):
        return read_texture(self.context.texture(self.graph.depth_output), 1)[..., 0]

    def read_vector(self):
        return read_texture(self.context.texture(self.graph.vector_output), 4)

    def read_light_groups(self) -> dict:
        """{light group: colour} of the groups drawn beside the colour (FramePlan.light_groups)."""
        return {
            group: read_texture(self.context.texture(target), 4)
            for group, target in zip(self.plan.light_groups, self.graph.group_outputs, strict=True)
        }

    def read_data(self, only=None) -> dict:
        """{target: image} of the data passes' targets (surface/data_plan.py); `only`: of
        those among these names alone."""
        channels = {"R32F": 1}
        return {
            t: read_texture(self.context.texture(t), channels.get(self.graph.targets[t].format, 4))
            for t in self.graph.data_outputs
            if only is None or t in only
        }


class Renderer:
    def __init__(self):
        self.shaders = ShaderCache()
        self.meshes = GpuMeshCache()
        self.textures = GpuTextureCache()
        self.targets = TargetPool()
        self.post_targets = TargetPool()  # a post graph's over a colour drawn in parts
        self._pass_types = load_passes(importlib.import_module(__package__))
        self._passes = {}  # kind -> GpuPass, made when a frame first needs one
        self._ggx_tables = None
        self._metal_albedo_table = None
        self._fullscreen = None
        self.world_bake = WorldBake(self)
        self.levels_of_detail = LevelsOfDetail()

    def ggx_tables(self):
        """Cycles' GGX tables as textures, made the first time a material needs them."""
        if self._ggx_tables is None:
            self._ggx_tables = make_ggx_tables()
        return self._ggx_tables

    def fullscreen_triangle(self, shader):
        """The full-screen triangle's batch (gpu/fullscreen.py), made once for the renderer's
        full-screen shaders (they share its vertex format)."""
        if self._fullscreen is None:
            self._fullscreen = fullscreen_batch(shader)
        return self._fullscreen

    def metal_albedo_table(self):
        """The F82 metal's albedo weights (reference/world_light.py), for world-lit surfaces."""
        if self._metal_albedo_table is None:
            self._metal_albedo_table = make_metal_albedo_table()
        return self._metal_albedo_table

    def pass_for(self, kind):
        made = self._passes.get(kind)
        if made is None:
            made = self._passes[kind] = self._pass_types[kind](self)
        return made

    def free(self):
        for gpu_pass in self._passes.values():
            gpu_pass.free()
        self._passes.clear()
        self._ggx_tables = self._metal_albedo_table = self._fullscreen = None
        self.world_bake.free()
        self.targets.free()
        self.post_targets.free()
        self.shaders.clear()
        self.meshes.clear()
        self.textures.clear()

    def render(self, snapshot, camera, settings, *, progress=None, should_stop=None, sync=False):
        """Render `snapshot` from `camera`; returns a FrameOutput (GPU textures + stats)."""
        start = time.perf_counter()
        compiled_before = self.shaders.compiled_count
        # The world's bake comes first: a sun taken out of it is one of the frame's lights.
        levels = texture_levels(snapshot, settings)
        bakes_before = self.world_bake.count
        source = snapshot
        snapshot = self.levels_of_detail.apply(snapshot, camera)
        snapshot, sun_warnings = self.world_bake.with_sun(snapshot, settings, levels[0])
        bake_ms = 1000.0 * (time.perf_counter() - start)
        graph = plan_frame(snapshot, camera, settings, levels)
        graph.frame.warnings.extend(sun_warnings)
        if graph.frame.dof_lens is not None:  # gathered: every sample through the lens's centre
            camera = replace(camera, lens=None)
        self.targets.prepare(graph)
        ctx = FrameContext(self, graph, snapshot, camera, settings)
        frame = graph.frame
        # The images at this frame's texture budget (those of the scene's materials).
        self.textures.drops = frame.texture_drops
        self.textures.keep_only(snapshot.textures)
        # Keep the meshes this frame draws or casts shadows with, and both levels of detail
        # of an object that has two (it may cross its screen size at the next redraw).
        self.meshes.keep_only(
            {d.mesh_key for d in frame.draws}
            | {i.mesh_key for i in snapshot.instances if i.casts_shadow}
            | {key for i in source.instances if i.lod for key in (i.mesh_key, i.lod[0])}
        )
        cancelled, timings = execute(
            graph, ctx, self.pass_for, progress=progress, should_stop=should_stop, sync=sync
        )
        stats = {
            "width": graph.width,
            "height": graph.height,
            "samples": graph.samples,
            "passes": timings,
            "skipped": ctx.skipped,
            "draw_calls": ctx.draw_calls,
            "triangles": frame.triangle_count * graph.samples,
            "objects_culled": frame.culled_count,
            "lower_detail": self.levels_of_detail.swapped,  # instances at their lower detail
            # Occlusion culling (core/occlusion_culling.py): occluders, draws tested, culled.
            "occlusion": ctx.occlusion_stats,
            "shader_variants_compiled": self.shaders.compiled_count - compiled_before,
            "targets": {k: list(v) for k, v in self.targets.allocated().items()},
            "texture_mib": round(frame.texture_bytes / 2**20, 3),
            # Each shadow map's tile, [page, x, y, size] (size 0: a face that sees no caster),
            # and the atlas's pages and their size.
            "shadow_tiles": [list(layer.tile) for layer in frame.shadows.layers]
            if frame.shadows
            else [],
            "shadow_pages": frame.shadows.pages if frame.shadows else 0,
            "shadow_page_size": frame.shadows.page_size if frame.shadows else 0,
            "shadowed_lights": len(frame.shadows.first_layer) if frame.shadows else 0,
            # The world's bake before planning (0 when it was kept) and the suns it gave.
            "world_bake_ms": round(bake_ms, 3) if self.world_bake.count > bakes_before else 0.0,
            "world_suns": self.world_bake.lights_made,
            "exposure_ev": ctx.exposure_ev,  # None: no auto exposure
            "total_ms": 1000.0 * (time.perf_counter() - start),
        }
        return FrameOutput(graph=graph, context=ctx, stats=stats, cancelled=cancelled)

    def post_process(self, color, settings, *, sync=False):
        """The post passes over a colour drawn in parts ((height, width, 4), rows bottom-up:
        the sum of a frame's motion steps); returns (colour, [{"name", "ms"}], exposure_ev)."""
        texture, timings, exposure_ev = self.post_process_texture(
            float_texture(color), settings, sync=sync
        )
        return read_texture(texture, 4), timings, exposure_ev

    def post_process_texture(self, texture, settings, *, sync=False):
        """The post passes over a colour texture drawn in parts (the viewport's progressive
        sum: viewport_progress.py); returns (texture, [{"name", "ms"}], exposure_ev). Its
        targets have their own pool, so the frame's targets stay allocated for the next
        part."""
        graph = plan_post_graph(texture.width, texture.height, settings)
        self.post_targets.prepare(graph)
        ctx = FrameContext(self, graph, None, None, settings, targets=self.post_targets)
        ctx.provide(POST_INPUT, texture)
        _cancelled, timings = execute(graph, ctx, self.pass_for, sync=sync)
        return ctx.texture(graph.color_output), timings, ctx.exposure_ev
