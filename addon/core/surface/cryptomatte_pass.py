"""Cryptomatte's GPU pass (cryptomatte_plan.py): one AA sample's ids drawn with the
CRYPTO_BUFFER variant (hashed alpha kept, as the depth passes keep it, and a blended alpha
dithered the same way: a transparent surface covers its alpha's share of the samples and the
one behind it the rest, as in Cycles), then full-screen passes adding them to each kind's
ranks, as many kinds a pass as a framebuffer holds (shaders/surface/cryptomatte_ranks_frag.glsl)."""

import gpu

from ..cryptomatte import CRYPTO_CHANNEL
from ..gpu.fullscreen import fullscreen_vertex_stage
from ..graph.gpu_passes import GpuPass
from ..limits import FRAMEBUFFER_COLORS_MAX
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
        ids = ctx.texture(CRYPTO_IDS)
        # As many kinds a draw as the framebuffer takes (three of Levels 6: two draws).
        for kinds in kind_groups(options):
            shader = self.renderer.shaders.get(
                ("cryptomatte_ranks", kinds, options.textures, first),
                lambda kinds=kinds: ranks_info(kinds, options.textures, first),
            )
            outputs = [
                crypto_ranks(k, node.ranks_out, i) for k in kinds for i in range(options.textures)
            ]
            ranks_fb = ctx.framebuffer(colors=tuple(outputs))
            with ranks_fb.bind():
                shader.bind()
                shader.uniform_float("sample_weight", node.weight)
                shader.uniform_sampler("crypto_ids", ids)
                if not first:
                    for g, kind in enumerate(kinds):
                        for i in range(options.textures):
                            ranks = ctx.texture(crypto_ranks(kind, node.ranks_in, i))
                            shader.uniform_sampler(f"ranks_in_{g}_{i}", ranks)
                self.renderer.fullscreen_triangle(shader).draw(shader)
            ctx.draw_calls += 1
        return fb


def kind_groups(options) -> list:
    """The kinds in groups of as many as one framebuffer's targets hold."""
    per_draw = max(1, FRAMEBUFFER_COLORS_MAX // options.textures)
    return [options.kinds[i : i + per_draw] for i in range(0, len(options.kinds), per_draw)]


def ranks_info(kinds: tuple, textures: int, first: bool) -> gpu.types.GPUShaderCreateInfo:
    """The ranks pass's shader for `kinds`, two ranks in each of `textures` textures a kind
    (as Cycles: Levels 5 ranks six); `first`: the frame's first sample, which starts from
    empty ranks instead of reading them."""
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    info.define("LUCENT_CRYPTO_RANKS", str(2 * textures))
    info.push_constant("FLOAT", "sample_weight")
    info.sampler(0, "FLOAT_2D", "crypto_ids")
    if not first:
        for g in range(len(kinds)):
            for i in range(textures):
                info.sampler(1 + g * textures + i, "FLOAT_2D", f"ranks_in_{g}_{i}")
    for g in range(len(kinds)):
        for i in range(textures):
            info.fragment_out(g * textures + i, "VEC4", f"out_ranks_{g}_{i}")
    info.fragment_source(
        join_sources(
            [], "", ["surface/cryptomatte_ranks_frag.glsl"], _main_glsl(kinds, textures, first)
        )
    )
    return info


def _main_glsl(kinds, textures: int, first: bool) -> str:
    """main(): per kind, its ranks read (or empty), the sample's id added, the ranks written."""
    ranks = 2 * textures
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
            f"    if (sample_ids.w > 0.0) {{ /* a surface: the background adds to no rank */\n"
            f"      add_to_ranks(sample_ids[{CRYPTO_CHANNEL[kind]}], rank_id, rank_coverage);\n    }}\n"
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
        "  vec4 sample_ids = texelFetch(crypto_ids, pixel, 0);\n" + "".join(blocks) + "}\n"
    )
