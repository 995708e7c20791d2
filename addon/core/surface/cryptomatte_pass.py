"""Cryptomatte's GPU pass (cryptomatte_plan.py): one AA sample's ids drawn with the
CRYPTO_BUFFER variant (hashed alpha kept, as the depth passes keep it, and a blended alpha
dithered the same way: a transparent surface covers its alpha's share of the samples and the
one behind it the rest, as in Cycles), then per kind a full-screen pass adding them to the ranks
(shaders/surface/cryptomatte_ranks_frag.glsl)."""

import gpu

from ..cryptomatte import CRYPTO_CHANNEL
from ..gpu.fullscreen import fullscreen_vertex_stage
from ..graph.gpu_passes import GpuPass
from ..shader_sources import join_sources
from ..variant import CRYPTO_BUFFER
from .cryptomatte_plan import CRYPTO_IDS, crypto_ranks
from .draws import draw_surfaces
from .sample_camera import sample_frame
from .surface_plan import SCENE_DEPTH


class CryptomattePass(GpuPass):
    kind = "cryptomatte"

    def execute(self, node, ctx):
        _view_projection, frame_ubo = sample_frame(ctx, node)
        fb = ctx.framebuffer(depth=SCENE_DEPTH, colors=(CRYPTO_IDS,))
        with fb.bind():
            fb.clear(color=(0.0, 0.0, 0.0, 0.0), depth=1.0)
            draw_surfaces(ctx, ctx.depth_draws(CRYPTO_BUFFER, blended_hashed=True), frame_ubo)
        options, first = node.options, node.ranks_in < 0
        shader = self.renderer.shaders.get(
            ("cryptomatte_ranks", options.textures, first),
            lambda: ranks_info(options.textures, first),
        )
        ids = ctx.texture(CRYPTO_IDS)
        for kind in options.kinds:
            outputs = [crypto_ranks(kind, node.ranks_out, i) for i in range(options.textures)]
            ranks_fb = ctx.framebuffer(colors=tuple(outputs))
            with ranks_fb.bind():
                shader.bind()
                shader.uniform_int("crypto_channel", CRYPTO_CHANNEL[kind])
                shader.uniform_float("sample_weight", node.weight)
                shader.uniform_sampler("crypto_ids", ids)
                if not first:
                    for i in range(options.textures):
                        ranks = ctx.texture(crypto_ranks(kind, node.ranks_in, i))
                        shader.uniform_sampler(f"ranks_in_{i}", ranks)
                self.renderer.fullscreen_triangle(shader).draw(shader)
            ctx.draw_calls += 1
        return fb


def ranks_info(textures: int, first: bool) -> gpu.types.GPUShaderCreateInfo:
    """The ranks pass's shader for a kind of two ranks in each of `textures` textures (as
    Cycles: Levels 5 ranks six); `first`: the frame's first sample, which starts from empty
    ranks instead of reading them."""
    ranks = 2 * textures
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    info.define("LUCENT_CRYPTO_TEXTURES", str(textures))
    info.define("LUCENT_CRYPTO_RANKS", str(ranks))
    info.push_constant("INT", "crypto_channel")
    info.push_constant("FLOAT", "sample_weight")
    info.sampler(0, "FLOAT_2D", "crypto_ids")
    if not first:
        for i in range(textures):
            info.sampler(1 + i, "FLOAT_2D", f"ranks_in_{i}")
    for i in range(textures):
        info.fragment_out(i, "VEC4", f"out_ranks_{i}")
    info.fragment_source(
        join_sources(
            [], _ranks_io_glsl(textures, ranks, first), ["surface/cryptomatte_ranks_frag.glsl"]
        )
    )
    return info


def _ranks_io_glsl(textures: int, ranks: int, first: bool) -> str:
    """read_ranks / write_ranks: the ranks' (id, coverage) pairs, two a texture, as arrays."""
    reads, writes = [], []
    for i in range(textures):
        pair = (2 * i, 2 * i + 1)
        if not first:
            reads.append(f"  vec4 texels_{i} = texelFetch(ranks_in_{i}, pixel, 0);\n")
        for rank, (id_channel, coverage_channel) in zip(pair, ("xy", "zw"), strict=True):
            if rank >= ranks:
                continue
            source = (
                ("0.0", "0.0")
                if first
                else (f"texels_{i}.{id_channel}", f"texels_{i}.{coverage_channel}")
            )
            reads.append(
                f"  rank_id[{rank}] = {source[0]};\n  rank_coverage[{rank}] = {source[1]};\n"
            )
        second = f"rank_id[{pair[1]}], rank_coverage[{pair[1]}]" if pair[1] < ranks else "0.0, 0.0"
        writes.append(
            f"  out_ranks_{i} = vec4(rank_id[{pair[0]}], rank_coverage[{pair[0]}], {second});\n"
        )
    arrays = f"float rank_id[{ranks}], float rank_coverage[{ranks}]"
    out_arrays = f"out float rank_id[{ranks}], out float rank_coverage[{ranks}]"
    return (
        f"void read_ranks(ivec2 pixel, {out_arrays})\n{{\n{''.join(reads)}}}\n"
        f"void write_ranks({arrays})\n{{\n{''.join(writes)}}}\n"
    )
