"""Cryptomatte's GPU passes (cryptomatte_plan.py): one AA sample's ids drawn with the
CRYPTO_BUFFER variant (hashed alpha kept, as the depth passes keep it, and a blended alpha
dithered the same way: a transparent surface covers its alpha's share of the samples and the
one behind it the rest, as in Cycles) into its slot of the batch (CryptomatteIdsPass); then,
once a batch, full-screen passes adding the batch's ids to each kind's ranks, as many kinds a
pass as a framebuffer holds (CryptomattePass, shaders/surface/cryptomatte_ranks_frag.glsl)."""

from dataclasses import replace

import gpu
import numpy as np

from ..aa_pattern import jitter_projection
from ..blocks import gl_matrix, pack_frame
from ..cryptomatte import CRYPTO_CHANNEL
from ..gpu.fullscreen import fullscreen_vertex_stage
from ..graph.gpu_passes import GpuPass
from ..limits import FRAMEBUFFER_COLORS_MAX
from ..shader_sources import join_sources
from ..shutter_time import matrix_at, matrix_path
from ..variant import CRYPTO_BUFFER
from .cryptomatte_plan import crypto_ids, crypto_ranks
from .draws import draw_surfaces, instance_blocks_for
from .sample_camera import frame_sample, sample_frame
from .surface_plan import SCENE_DEPTH


class CryptomatteIdsPass(GpuPass):
    kind = "cryptomatte_ids"

    def execute(self, node, ctx):
        draws = ctx.depth_draws(CRYPTO_BUFFER, blended_hashed=True)
        # Over the shutter where the blur is reconstructed (planned with a time only then; not
        # through a lens: a sample's time and lens point together are not drawn).
        if node.time is not None and ctx.camera.lens is None:
            frame_ubo, draws = _ids_at_time(ctx, node, draws, ctx.settings.motion_velocity)
        else:
            _view_projection, frame_ubo = sample_frame(ctx, node)
        fb = ctx.framebuffer(depth=SCENE_DEPTH, colors=(crypto_ids(node.slot),))
        with fb.bind():
            fb.clear(color=(0.0, 0.0, 0.0, 0.0), depth=1.0)
            draw_surfaces(ctx, draws, frame_ubo)
        return fb


class CryptomattePass(GpuPass):
    kind = "cryptomatte"

    def execute(self, node, ctx):
        options, first, count = node.options, node.ranks_in < 0, node.count
        ids = [ctx.texture(crypto_ids(s)) for s in range(count)]
        # As many kinds a draw as the framebuffer takes (three of Levels 6: two draws).
        fb = None
        for kinds in kind_groups(options):
            shader = self.renderer.shaders.get(
                ("cryptomatte_ranks", kinds, options.textures, first, count),
                lambda kinds=kinds: ranks_info(kinds, options.textures, first, count),
            )
            outputs = [
                crypto_ranks(k, node.ranks_out, i) for k in kinds for i in range(options.textures)
            ]
            fb = ctx.framebuffer(colors=tuple(outputs))
            with fb.bind():
                shader.bind()
                shader.uniform_float("sample_weight", node.weight)
                for s, texture in enumerate(ids):
                    shader.uniform_sampler(f"crypto_ids_{s}", texture)
                if not first:
                    for g, kind in enumerate(kinds):
                        for i in range(options.textures):
                            ranks = ctx.texture(crypto_ranks(kind, node.ranks_in, i))
                            shader.uniform_sampler(f"ranks_in_{g}_{i}", ranks)
                self.renderer.fullscreen_triangle(shader).draw(shader)
            ctx.draw_calls += 1
        return fb


def _ids_at_time(ctx, node, draws, velocity):
    """(the frame block, `draws`) of `node`'s AA sample at its time of the shutter, where
    motion blur is reconstructed: the frame's colour is drawn at one instant and blurred
    afterwards, but a matte covers what an object covers over the shutter, as Cycles' samples
    at every time of it do. The camera's view-projection and every draw's matrices as
    core/shutter_time.py moves them through the opening, the frame and the closing (ids read
    no normal); a draw of instances that do not move is kept as it is."""
    t, middle = node.time, velocity.frame_time
    camera = ctx.camera
    view_projection = matrix_path(
        velocity.view_projection_open,
        np.asarray(camera.projection_matrix) @ camera.view_matrix,
        velocity.view_projection_close,
        t,
        middle,
    )
    jittered = jitter_projection(view_projection, node.offset, ctx.graph.width, ctx.graph.height)
    sample, samples = frame_sample(ctx, node)
    frame_ubo = gpu.types.GPUUniformBuf(pack_frame(camera, jittered, sample, samples))
    instances = ctx.snapshot.instances

    def path(index):
        model = instances[index].matrix_world
        opened, closed = velocity.instances.get(instances[index].motion_key, (model, model))
        return opened, model, closed

    moved = []
    for draw in draws:
        paths = [path(i) for i in (draw.instances or (draw.instance_index,))]
        if all(np.array_equal(a, b) and np.array_equal(b, c) for a, b, c in paths):
            moved.append(draw)  # where it is at every time: matrix_at would give it back
        elif draw.instance_blocks:
            models = np.array([matrix_at(*p, t, middle) for p in paths])
            moved.append(replace(draw, instance_blocks=instance_blocks_for(models)))
        else:
            model = matrix_at(*paths[0], t, middle)
            moved.append(replace(draw, model=gl_matrix(model).tolist()))
    return frame_ubo, moved


def kind_groups(options) -> list:
    """The kinds in groups of as many as one framebuffer's targets hold."""
    per_draw = max(1, FRAMEBUFFER_COLORS_MAX // options.textures)
    return [options.kinds[i : i + per_draw] for i in range(0, len(options.kinds), per_draw)]


def ranks_info(
    kinds: tuple, textures: int, first: bool, count: int
) -> gpu.types.GPUShaderCreateInfo:
    """The ranks pass's shader for `kinds`, two ranks in each of `textures` textures a kind
    (as Cycles: Levels 5 ranks six), adding `count` samples' ids; `first`: the frame's first
    batch, which starts from empty ranks instead of reading them."""
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    info.define("LUCENT_CRYPTO_RANKS", str(2 * textures))
    info.push_constant("FLOAT", "sample_weight")
    for s in range(count):
        info.sampler(s, "FLOAT_2D", f"crypto_ids_{s}")
    if not first:
        for g in range(len(kinds)):
            for i in range(textures):
                info.sampler(count + g * textures + i, "FLOAT_2D", f"ranks_in_{g}_{i}")
    for g in range(len(kinds)):
        for i in range(textures):
            info.fragment_out(g * textures + i, "VEC4", f"out_ranks_{g}_{i}")
    info.fragment_source(
        join_sources(
            [],
            "",
            ["surface/cryptomatte_ranks_frag.glsl"],
            _main_glsl(kinds, textures, first, count),
        )
    )
    return info


def _main_glsl(kinds, textures: int, first: bool, count: int) -> str:
    """main(): the batch's ids; per kind, its ranks read (or empty), each sample's id added in
    the samples' order, the ranks written."""
    ranks = 2 * textures
    fetches = "".join(
        f"  sample_ids[{s}] = texelFetch(crypto_ids_{s}, pixel, 0);\n" for s in range(count)
    )
    blocks = []
    for g, kind in enumerate(kinds):
        lines = [f"  {{ /* {kind} */\n", f"    float rank_id[{ranks}], rank_coverage[{ranks}];\n"]
        for i in range(textures):
            if first:
                lines.append(f"    vec4 texels_{i} = vec4(0.0);\n")
            else:
                lines.append(f"    vec4 texels_{i} = texelFetch(ranks_in_{g}_{i}, pixel, 0);\n")
            lines.append(
                f"    rank_id[{2 * i}] = texels_{i}.x; rank_coverage[{2 * i}] = texels_{i}.y;\n"
                f"    rank_id[{2 * i + 1}] = texels_{i}.z; rank_coverage[{2 * i + 1}] = texels_{i}.w;\n"
            )
        lines.append(
            f"    for (int s = 0; s < {count}; s++) {{\n"
            "      if (sample_ids[s].w > 0.0) { /* a surface: the background adds to no rank */\n"
            f"        add_to_ranks(sample_ids[s][{CRYPTO_CHANNEL[kind]}], rank_id, rank_coverage);\n"
            "      }\n    }\n"
        )
        for i in range(textures):
            lines.append(
                f"    out_ranks_{g}_{i} = vec4(rank_id[{2 * i}], rank_coverage[{2 * i}], "
                f"rank_id[{2 * i + 1}], rank_coverage[{2 * i + 1}]);\n"
            )
        lines.append("  }\n")
        blocks.append("".join(lines))
    return (
        "void main()\n{\n  ivec2 pixel = ivec2(gl_FragCoord.xy);\n"
        f"  vec4 sample_ids[{count}];\n" + fetches + "".join(blocks) + "}\n"
    )
