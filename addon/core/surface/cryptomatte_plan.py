"""Cryptomatte's planning rule (core/cryptomatte.py): after each AA sample's surfaces, one
draw of every surface's ids at that sample's jitter and lens point, and full-screen passes
adding the sample's id to the pixel's ranks of each kind asked for. The ranks ping-pong between two
sets of targets; the last sample writes the set named 0, which the frame reads back."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec
from .surface_plan import SCENE_DEPTH

CRYPTO_IDS = "crypto_ids"  # one sample's ids: object, material, asset, and 1 where hit


def crypto_ranks(kind: str, ranks_set: int, index: int) -> str:
    """The target of a kind's ranks `index` (two ranks each) in set `ranks_set` (0 or 1)."""
    return f"crypto_{kind}[{ranks_set}][{index}]"


@dataclass(frozen=True, kw_only=True)
class CryptomatteNode(PassNode):
    """One AA sample's ids into the ranks of each kind asked for."""

    kind = "cryptomatte"
    offset: tuple  # the sample's sub-pixel offset, in pixels
    options: object  # cryptomatte.CryptoOptions
    ranks_in: int  # the set it adds to (-1: none, the first sample)
    ranks_out: int
    weight: float  # the sample's share of the pixel


def final_ranks(options) -> tuple:
    """The targets holding the frame's ranks, every kind's in order."""
    return tuple(
        crypto_ranks(kind, 0, index) for kind in options.kinds for index in range(options.textures)
    )


def plan_cryptomatte_sample(graph, frame, settings, sample):
    options = settings.cryptomatte
    if options is None or not frame.draws:
        return
    graph.declare(CRYPTO_IDS, TargetSpec("RGBA32F"))
    graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    # The set the last sample writes is set 0.
    ranks_out = (graph.samples - 1 - sample) % 2
    ranks_in = -1 if sample == 0 else 1 - ranks_out
    writes, reads = [CRYPTO_IDS, SCENE_DEPTH], []
    for kind in options.kinds:
        for index in range(options.textures):
            graph.declare(crypto_ranks(kind, ranks_out, index), TargetSpec("RGBA32F"))
            writes.append(crypto_ranks(kind, ranks_out, index))
            if ranks_in >= 0:
                reads.append(crypto_ranks(kind, ranks_in, index))
    graph.add(
        CryptomatteNode(
            name=f"cryptomatte[{sample}]",
            reads=tuple(reads),
            writes=tuple(writes),
            sample=sample,
            offset=tuple(float(v) for v in frame.sample_offsets[sample]),
            options=options,
            ranks_in=ranks_in,
            ranks_out=ranks_out,
            weight=1.0 / graph.samples,
        )
    )
    if sample == graph.samples - 1:
        graph.data_outputs += final_ranks(options)
