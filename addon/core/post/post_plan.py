"""The post-processing passes of a frame (pure Python): planned after the last sample (a
POST_RULE of core/plan.py) from the colour the samples left, only for the effects that are on.
A frame drawn in parts (motion blur's time steps) plans them once, over the parts' sum
(plan_post_graph). Each pass reads and writes whole targets of its own size."""

from dataclasses import dataclass

from ...reference.bloom import chain_length, dual_canvas
from ..graph.frame_graph import FrameGraph, PassNode, TargetSpec
from .post_options import post_enabled

POST_COLOR = "post_color"  # the frame's colour after post-processing
POST_INPUT = "post_input"  # the colour a post-only graph starts from (given, not drawn)
BLOOM_HIGHLIGHTS = "bloom_highlights"
BLOOM_BOX = "bloom_box"  # the thesis chain's 1/16 image
BLOOM_ACROSS = "bloom_across"  # its horizontal blur
BLOOM_BLURRED = "bloom_blurred"
EXPOSURE_METER = "exposure_meter"


def bloom_down(level: int) -> str:
    return f"bloom_down[{level}]"


def bloom_up(level: int) -> str:
    return f"bloom_up[{level}]"


@dataclass(frozen=True, kw_only=True)
class BloomHighlightsNode(PassNode):
    """The highlights of reads[0] on the dual chain's canvas, the frame at `offset`."""

    kind = "bloom_highlights"
    offset: tuple
    threshold: float
    knee: float
    maximum: float


@dataclass(frozen=True, kw_only=True)
class BloomDownNode(PassNode):
    """The 13-tap downsample of reads[0] into writes[0] (Karis' average on the first level)."""

    kind = "bloom_down"
    karis: bool


@dataclass(frozen=True, kw_only=True)
class BloomUpNode(PassNode):
    """reads[0] plus the tent upsample of reads[1], into writes[0]."""

    kind = "bloom_up"


@dataclass(frozen=True, kw_only=True)
class BloomBoxNode(PassNode):
    kind = "bloom_box"


@dataclass(frozen=True, kw_only=True)
class BloomBlurNode(PassNode):
    """The 7 x 7 Gaussian: along `axis` ("x" or "y"), or "2d" in one pass."""

    kind = "bloom_blur"
    axis: str


@dataclass(frozen=True, kw_only=True)
class ExposureMeterNode(PassNode):
    kind = "exposure_meter"
    options: object  # post_options.ExposureOptions


@dataclass(frozen=True, kw_only=True)
class CompositeNode(PassNode):
    """reads[0] is the frame's colour; the bloom's image (and highlights) and the meter follow."""

    kind = "post_composite"
    bloom: object = None  # post_options.BloomOptions
    bloom_levels: int = 0  # the dual chain's length
    bloom_image: str = ""
    bloom_offset: tuple = (0, 0)  # the frame's place on the dual chain's canvas
    metered: bool = False
    grade: str = "NONE"


def _rgba(size) -> TargetSpec:
    return TargetSpec("RGBA32F", size=size)


def _plan_dual(graph, source, bloom) -> tuple:
    """The dual chain: highlights, downsamples, upsamples, on a canvas of exact halves
    (reference/bloom.py dual_canvas). Returns (image, levels, offset, reads)."""
    levels = chain_length(graph.width, graph.height, bloom.size)
    canvas, offset = dual_canvas(graph.width, graph.height, levels)
    graph.declare(BLOOM_HIGHLIGHTS, _rgba(canvas))
    graph.add(
        BloomHighlightsNode(
            name="bloom_highlights",
            reads=(source,),
            writes=(BLOOM_HIGHLIGHTS,),
            offset=offset,
            threshold=bloom.threshold,
            knee=bloom.knee,
            maximum=bloom.maximum,
        )
    )
    previous = BLOOM_HIGHLIGHTS
    for level in range(1, levels + 1):
        size = (canvas[0] >> level, canvas[1] >> level)
        graph.declare(bloom_down(level), _rgba(size))
        graph.add(
            BloomDownNode(
                name=f"bloom_down[{level}]",
                reads=(previous,),
                writes=(bloom_down(level),),
                karis=level == 1 and not bloom.scatter,  # scatter keeps light exactly
            )
        )
        previous = bloom_down(level)
    for level in range(levels - 1, 0, -1):
        graph.declare(bloom_up(level), _rgba((canvas[0] >> level, canvas[1] >> level)))
        graph.add(
            BloomUpNode(
                name=f"bloom_up[{level}]",
                reads=(bloom_down(level), previous),
                writes=(bloom_up(level),),
            )
        )
        previous = bloom_up(level)
    reads = (previous, BLOOM_HIGHLIGHTS) if bloom.scatter else (previous,)
    return previous, levels, offset, reads


def _plan_thesis(graph, source, bloom) -> tuple:
    """The thesis chain: the 1/16 box, then the Gaussian in two passes or one."""
    size = (max(1, (graph.width + 3) // 4), max(1, (graph.height + 3) // 4))
    graph.declare(BLOOM_BOX, _rgba(size))
    graph.declare(BLOOM_BLURRED, _rgba(size))
    graph.add(BloomBoxNode(name="bloom_box", reads=(source,), writes=(BLOOM_BOX,)))
    if bloom.kernel_2d:
        graph.add(
            BloomBlurNode(name="bloom_blur", reads=(BLOOM_BOX,), writes=(BLOOM_BLURRED,), axis="2d")
        )
    else:
        graph.declare(BLOOM_ACROSS, _rgba(size))
        graph.add(
            BloomBlurNode(name="bloom_blur_x", reads=(BLOOM_BOX,), writes=(BLOOM_ACROSS,), axis="x")
        )
        graph.add(
            BloomBlurNode(
                name="bloom_blur_y", reads=(BLOOM_ACROSS,), writes=(BLOOM_BLURRED,), axis="y"
            )
        )
    return BLOOM_BLURRED, 0, (0, 0), (BLOOM_BLURRED,)


def plan_post(graph, frame, settings):
    """POST_RULE: the effects that are on, from graph.color_output into POST_COLOR."""
    if not post_enabled(settings):
        return
    source = graph.color_output
    reads = [source]
    bloom, image, levels, offset = settings.bloom, "", 0, (0, 0)
    if bloom is not None:
        plan = _plan_thesis if bloom.method == "THESIS" else _plan_dual
        image, levels, offset, bloom_reads = plan(graph, source, bloom)
        reads += bloom_reads
    exposure = settings.auto_exposure
    if exposure is not None:
        meter_size = (max(1, (graph.width + 3) // 4), max(1, (graph.height + 3) // 4))
        graph.declare(EXPOSURE_METER, TargetSpec("RG32F", size=meter_size))
        graph.add(
            ExposureMeterNode(
                name="exposure_meter", reads=(source,), writes=(EXPOSURE_METER,), options=exposure
            )
        )
        reads.append(EXPOSURE_METER)
    graph.declare(POST_COLOR, TargetSpec("RGBA32F"))
    graph.add(
        CompositeNode(
            name="post_composite",
            reads=tuple(reads),
            writes=(POST_COLOR,),
            bloom=bloom,
            bloom_levels=levels,
            bloom_image=image,
            bloom_offset=offset,
            metered=exposure is not None,
            grade=settings.color_grade,
        )
    )
    graph.color_output = POST_COLOR


def plan_post_graph(width: int, height: int, settings) -> FrameGraph:
    """A graph of the post passes alone, over a colour given as POST_INPUT (the sum of a
    frame's motion steps, each drawn without them: bloom and exposure of the blurred frame)."""
    graph = FrameGraph(width=width, height=height, samples=1)
    graph.declare(POST_INPUT, TargetSpec("RGBA32F", persistent=True))
    graph.color_output = POST_INPUT
    plan_post(graph, None, settings)
    graph.validate()
    return graph
