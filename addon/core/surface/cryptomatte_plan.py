"""Cryptomatte's planning rule (core/cryptomatte.py): after each AA sample's surfaces, one
draw of every surface's ids at that sample's jitter and lens point into the sample's own ids
target; after each batch of up to ACCUMULATE_BATCH samples, one full-screen pass adding the
batch's ids, sample by sample in order, to the pixel's ranks of each kind asked for. The ranks
ping-pong between two sets of targets from batch to batch; the last batch writes the set named
0, which the frame reads back. Adding a batch in one pass is what adding each sample in a pass
of its own was, bit for bit (the same additions in the same order), without reading and
writing every rank target at every sample."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec
from ..limits import ACCUMULATE_BATCH
from ..shutter_time import sample_time
from .surface_plan import SCENE_DEPTH


def crypto_ids(slot: int) -> str:
    """One sample's ids (object, material, asset, and 1 where hit), at `slot` of its batch."""
    return f"crypto_ids[{slot}]"


def crypto_ranks(kind: str, ranks_set: int, index: int) -> str:
    """The target of a kind's ranks `index` (two ranks each) in set `ranks_set` (0 or 1)."""
    return f"crypto_{kind}[{ranks_set}][{index}]"


@dataclass(frozen=True, kw_only=True)
class CryptomatteIdsNode(PassNode):
    """One AA sample's ids, drawn at its jitter into its slot of the batch."""

    kind = "cryptomatte_ids"
    offset: tuple  # the sample's sub-pixel offset, in pixels
    slot: int
    # Its time of the shutter (0 opening, 1 closing) where motion blur is reconstructed
    # (core/shutter_time.py, cryptomatte_pass._ids_at_time); None: the frame's instant.
    time: float | None = None


@dataclass(frozen=True, kw_only=True)
class CryptomatteNode(PassNode):
    """A batch of AA samples' ids into the ranks of each kind asked for."""

    kind = "cryptomatte"
    options: object  # cryptomatte.CryptoOptions
    count: int  # the batch's samples (crypto_ids 0 .. count - 1)
    ranks_in: int  # the set it adds to (-1: none, the first batch)
    ranks_out: int
    weight: float  # a sample's share of the pixel


def final_ranks(options) -> tuple:
    """The targets holding the frame's ranks, every kind's in order."""
    return tuple(
        crypto_ranks(kind, 0, index) for kind in options.kinds for index in range(options.textures)
    )


def plan_cryptomatte_sample(graph, frame, settings, sample):
    options = settings.cryptomatte
    if options is None or not frame.draws:
        return
    batch = min(graph.samples, ACCUMULATE_BATCH)
    slot = sample % batch
    graph.declare(crypto_ids(slot), TargetSpec("RGBA32F"))
    graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    graph.add(
        CryptomatteIdsNode(
            name=f"cryptomatte_ids[{sample}]",
            writes=(crypto_ids(slot), SCENE_DEPTH),
            sample=sample,
            offset=tuple(float(v) for v in frame.sample_offsets[sample]),
            slot=slot,
            time=sample_time(sample) if settings.motion_velocity is not None else None,
        )
    )
    if slot != batch - 1 and sample != graph.samples - 1:
        return
    # The set the last batch writes is set 0.
    batches = -(-graph.samples // batch)
    number = sample // batch
    ranks_out = (batches - 1 - number) % 2
    ranks_in = -1 if number == 0 else 1 - ranks_out
    writes, reads = [], [crypto_ids(k) for k in range(slot + 1)]
    for kind in options.kinds:
        for index in range(options.textures):
            graph.declare(crypto_ranks(kind, ranks_out, index), TargetSpec("RGBA32F"))
            writes.append(crypto_ranks(kind, ranks_out, index))
            if ranks_in >= 0:
                reads.append(crypto_ranks(kind, ranks_in, index))
    graph.add(
        CryptomatteNode(
            name=f"cryptomatte[{number}]",
            reads=tuple(reads),
            writes=tuple(writes),
            sample=sample,
            options=options,
            count=slot + 1,
            ranks_in=ranks_in,
            ranks_out=ranks_out,
            weight=1.0 / graph.samples,
        )
    )
    if sample == graph.samples - 1:
        graph.data_outputs += final_ranks(options)
