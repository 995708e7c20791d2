"""Runs a frame graph: each node by the GPU pass of its kind, in order, with per-pass timing,
skipping, cancellation between AA samples, progress after each, and the stats."""

import time
from dataclasses import replace
from functools import cached_property

import gpu
import numpy as np

from ..blocks import pack_lights, pack_shadow
from ..gpu.textures import float_texture
from ..light_table import cached_light_table, reach_sq
from ..surface.draws import depth_only, instance_blocks_of, prepare_draws


class FrameContext:
    """What the passes of one frame share. GPU objects several passes need (the prepared
    draws, the light and shadow blocks) are made on first use, so a frame whose graph has no
    pass that needs them never makes them."""

    def __init__(self, renderer, graph, snapshot, camera, settings, targets=None):
        self.renderer = renderer
        self.targets = targets if targets is not None else renderer.targets
        self.graph = graph
        self.frame = graph.frame
        self.snapshot = snapshot
        self.camera = camera
        self.settings = settings
        self.draw_calls = 0
        self.skipped = []  # [{"name", "reason"}]
        self._provided = {}  # persistent targets, given by the passes that keep them
        self._depth_draws = {}  # depth-only variant -> the draws with it, made once a frame
        self.exposure_ev = None  # the exposure meter's (post/exposure_pass.py), when metered
        # Occlusion culling (surface/hiz_pass.py): per draw, hidden behind the occluders.
        self.occluded = None
        self.occluded_instances = {}  # instanced draw -> the instances it keeps
        self.occlusion_stats = None
        self._shaded_draws = None
        self._occluder_draws = None

    def provide(self, name, texture):
        self._provided[name] = texture

    def texture(self, name):
        provided = self._provided.get(name)
        return provided if provided is not None else self.targets.texture(name)

    def framebuffer(self, depth=None, colors=()):
        return self.targets.framebuffer(depth, colors)

    def skip(self, node, reason):
        self.skipped.append({"name": node.name, "reason": reason})
        return None

    @cached_property
    def draws(self) -> list:
        return prepare_draws(self.renderer, self.snapshot, self.frame.draws)

    @property
    def shaded_draws(self) -> list:
        """The draws the surface passes shade: those occlusion culling left (all without),
        an instanced one with the instances it left; made once a frame."""
        if self.occluded is None:
            return self.draws
        if self._shaded_draws is None:
            self._shaded_draws = [
                replace(d, instance_blocks=instance_blocks_of(self.snapshot, kept))
                if (kept := self.occluded_instances.get(i)) is not None
                else d
                for i, (d, hidden) in enumerate(zip(self.draws, self.occluded, strict=True))
                if not hidden
            ]
        return self._shaded_draws

    def depth_draws(self, variant, *, blended_hashed=False) -> list:
        """The draws that write depth, with the depth-only `variant` (DEPTH_ONLY, CAMERA_DEPTH):
        made once a frame, not once per AA sample of each mask pass (`blended_hashed`:
        draws.depth_only)."""
        key = (variant, blended_hashed)
        if key not in self._depth_draws:
            self._depth_draws[key] = depth_only(
                self.renderer, self.draws, variant, blended_hashed=blended_hashed
            )
        return self._depth_draws[key]

    @cached_property
    def _light_table(self) -> tuple:
        """(the light table's texels, TableLayout) of a frame past UNIFORM_LIGHTS_MAX lights,
        else (None, None)."""
        if not self.frame.lights.table:
            return None, None
        return cached_light_table(
            self.snapshot,
            self.frame.lights,
            self.settings,
            self.frame.light_disc_samples,
            self.frame.shadows,
        )

    @cached_property
    def light_ubo(self):
        lights = self.frame.lights
        return gpu.types.GPUUniformBuf(
            pack_lights(
                self.snapshot.lights,
                self.snapshot.world_color,
                self.frame.light_disc_samples,
                reach_sq(lights.reach),
                self._light_table[1],
            )
        )

    @cached_property
    def light_table(self):
        """The light table's texture (lights_data.glsl), where the frame has one."""
        texels, _layout = self._light_table
        return None if texels is None else float_texture(texels)

    @cached_property
    def shadows(self):
        """(ShadowBlock ubo, atlas) where the frame has shadow maps, else None."""
        layout = self.frame.shadows
        if not layout.layers:
            return None
        block = pack_shadow(layout, self.snapshot.lights, self.settings)
        return gpu.types.GPUUniformBuf(block), self.texture("shadow_atlas")

    @cached_property
    def background(self) -> tuple:
        # Premultiplied alpha: a transparent film shows nothing, not the world colour; nor
        # does a world hidden from camera rays (Cycles' ray visibility).
        if self.settings.film_transparent or not self.snapshot.world.camera_visible:
            return (0.0, 0.0, 0.0, 0.0)
        return (*np.asarray(self.snapshot.world_color, dtype=np.float32)[:3], 1.0)


def execute(graph, ctx, pass_for, *, progress=None, should_stop=None, sync=False):
    """Run `graph`; returns (cancelled, [{"name", "ms"}] of the passes that ran).

    GPU calls return before the work is done, so with `sync` each pass ends with a
    one-pixel readback of what it drew, which waits for it (real per-pass times)."""
    timings, current = [], None
    nodes = graph.nodes
    for i, node in enumerate(nodes):
        if node.sample is not None and node.sample != current:
            if should_stop is not None and should_stop():
                return True, timings
            current = node.sample
        start = time.perf_counter()
        framebuffer = pass_for(node.kind).execute(node, ctx)
        if framebuffer is not None:
            if sync:
                with framebuffer.bind():
                    framebuffer.read_color(0, 0, 1, 1, 4, 0, "FLOAT")
            timings.append({"name": node.name, "ms": 1000.0 * (time.perf_counter() - start)})
        ends_sample = i + 1 == len(nodes) or nodes[i + 1].sample != node.sample
        if node.sample is not None and ends_sample and progress is not None:
            progress((node.sample + 1) / graph.samples)
    return False, timings
