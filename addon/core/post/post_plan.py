"""The post-processing passes of a frame (pure Python): planned after the last sample (a
POST_RULE of core/plan.py) from the colour the samples left, only for the effects that are on.
A frame drawn in parts (motion blur's time steps) plans them once, over the parts' sum
(plan_post_graph). Each pass reads and writes whole targets of its own size."""

from dataclasses import dataclass

from ...reference.bloom import chain_length, dual_canvas
from ..graph.frame_graph import FrameGraph, PassNode, TargetSpec
from ..surface.surface_plan import SCENE_DEPTH, Z_PASS, CameraDepthNode
from .post_options import post_enabled

POST_COLOR = "post_color"  # the frame's colour after post-processing
POST_INPUT = "post_input"  # the colour a post-only graph starts from (given, not drawn)
BLOOM_HIGHLIGHTS = "bloom_highlights"
BLOOM_BOX = "bloom_box"  # the thesis chain's 1/16 image
BLOOM_ACROSS = "bloom_across"  # its horizontal blur
BLOOM_BLURRED = "bloom_blurred"
EXPOSURE_METER = "exposure_meter"
# Octahedral view normal, depth, the instance (-1: none): surface_frag LUCENT_GEOMETRY_BUFFER.
OUTLINE_GEOMETRY = "outline_geometry"
OUTLINE_DEPTH = "outline_depth"
OUTLINE_MASK = "outline_mask"
DOF_COLOR = "dof_color"  # the frame after the gathered depth of field
DOF_DEPTH = "dof_depth"  # the nearest of each pixel's 3 x 3 depths
DOF_TILES = "dof_tiles"  # the largest circle of confusion of each tile
DOF_NEIGHBORS = "dof_neighbors"  # ... of its 3 x 3 tiles
TRAIL_COLOR = "trail_color"  # the viewport's trail: the trail pass keeps its results
MOTION_BUFFER = "motion_buffer"  # motion over the shutter (px), camera depth
MOTION_DEPTH = "motion_depth"
MOTION_TILES = "motion_tiles"  # the largest motion of each tile
MOTION_NEIGHBORS = "motion_neighbors"  # ... of its 3 x 3 tiles
MOTION_COLOR = "motion_color"  # the frame blurred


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
class OutlineGeometryNode(PassNode):
    """The surfaces' geometry buffer at the pixel centres, from the lens's centre."""

    kind = "outline_geometry"
    offset: tuple = (0.0, 0.0)  # the pixel centres (surface/sample_camera.py)


@dataclass(frozen=True, kw_only=True)
class OutlineNode(PassNode):
    kind = "outline"
    options: object  # post_options.OutlineOptions


@dataclass(frozen=True, kw_only=True)
class DofNearDepthNode(PassNode):
    kind = "dof_near_depth"


@dataclass(frozen=True, kw_only=True)
class DofTilesNode(PassNode):
    """TileMax of the circles of confusion of reads[0] (depth; neighbors False) or the tiles'
    NeighborMax (True)."""

    kind = "dof_tiles"
    lens: object
    options: object
    neighbors: bool


@dataclass(frozen=True, kw_only=True)
class DofGatherNode(PassNode):
    """The camera's depth of field gathered from reads[0] (colour) and reads[1] (depth)."""

    kind = "dof_gather"
    lens: object  # camera_lens.LensData
    options: object  # post_options.DofGatherOptions


@dataclass(frozen=True, kw_only=True)
class MotionBufferNode(PassNode):
    """The surfaces' motion over the shutter and depth, at the pixel centres."""

    kind = "motion_buffer"
    velocity: object  # post_options.MotionVelocity
    offset: tuple = (0.0, 0.0)  # the pixel centres (surface/sample_camera.py)


@dataclass(frozen=True, kw_only=True)
class MotionTilesNode(PassNode):
    """TileMax of reads[0] (neighbors False) or NeighborMax of the tiles (True)."""

    kind = "motion_tiles"
    tile: int
    neighbors: bool


@dataclass(frozen=True, kw_only=True)
class MotionReconstructNode(PassNode):
    """reads: the colour, the motion buffer, the neighbourhoods' largest motion."""

    kind = "motion_reconstruct"
    velocity: object


@dataclass(frozen=True, kw_only=True)
class TrailNode(PassNode):
    """The viewport's exponential trail over reads[0] (trail_pass.py)."""

    kind = "trail"
    alpha: float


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
    outline: object = None  # post_options.OutlineOptions (its colour), with OUTLINE_MASK read
    lut: object = None  # post_options.LutData where the grade is LUT


def _rgba(size) -> TargetSpec:
    return TargetSpec("RGBA32F", size=size)


def _tile_grid(graph, tile: int) -> tuple:
    """(columns, rows) of `tile`-pixel tiles covering the frame."""
    return (-(-graph.width // tile), -(-graph.height // tile))


def _plan_tiles(graph, prefix, node_type, source, tiles, **fields):
    """`prefix`_tile_max: TileMax of `source` into tiles[0]; `prefix`_neighbor_max: its 3 x 3
    NeighborMax into tiles[1] (nodes of `node_type` with `fields`): the reach of the largest
    motion or blur near each tile."""
    for name, read, target, neighbors in (
        (f"{prefix}_tile_max", source, tiles[0], False),
        (f"{prefix}_neighbor_max", tiles[0], tiles[1], True),
    ):
        graph.add(
            node_type(name=name, reads=(read,), writes=(target,), neighbors=neighbors, **fields)
        )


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
    size = _tile_grid(graph, 4)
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


def _plan_outline(graph, outline):
    graph.declare(OUTLINE_GEOMETRY, TargetSpec("RGBA32F"))
    graph.declare(OUTLINE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    graph.declare(OUTLINE_MASK, TargetSpec("R32F"))
    graph.add(
        OutlineGeometryNode(name="outline_geometry", writes=(OUTLINE_GEOMETRY, OUTLINE_DEPTH))
    )
    graph.add(
        OutlineNode(
            name="outline",
            reads=(OUTLINE_GEOMETRY,),
            writes=(OUTLINE_MASK,),
            options=outline,
        )
    )


def _plan_motion(graph, velocity):
    """Motion blur reconstructed (McGuire et al. 2012): the motion buffer, its tiles and
    their neighbourhoods, the reconstruction."""
    tile = int(velocity.max_blur)
    tiles = _tile_grid(graph, tile)
    graph.declare(MOTION_BUFFER, TargetSpec("RGBA32F"))
    graph.declare(MOTION_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    graph.declare(MOTION_TILES, TargetSpec("RGBA32F", size=tiles))
    graph.declare(MOTION_NEIGHBORS, TargetSpec("RGBA32F", size=tiles))
    graph.declare(MOTION_COLOR, TargetSpec("RGBA32F"))
    graph.add(
        MotionBufferNode(
            name="motion_buffer", writes=(MOTION_BUFFER, MOTION_DEPTH), velocity=velocity
        )
    )
    _plan_tiles(
        graph, "motion", MotionTilesNode, MOTION_BUFFER, (MOTION_TILES, MOTION_NEIGHBORS), tile=tile
    )
    graph.add(
        MotionReconstructNode(
            name="motion_reconstruct",
            reads=(graph.color_output, MOTION_BUFFER, MOTION_NEIGHBORS),
            writes=(MOTION_COLOR,),
            velocity=velocity,
        )
    )
    graph.color_output = MOTION_COLOR


def _plan_dof_gather(graph, lens, options):
    """The gathered depth of field: camera depth at the pixel centres (the Z pass's, planned
    here when the view layer did not ask for it), then the gather."""
    if Z_PASS not in graph.targets:
        graph.declare(Z_PASS, TargetSpec("R32F"))
        graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
        graph.add(CameraDepthNode(name="dof_camera_depth", writes=(Z_PASS, SCENE_DEPTH)))
    tiles = _tile_grid(graph, int(options.max_size))
    graph.declare(DOF_DEPTH, TargetSpec("R32F"))
    graph.declare(DOF_TILES, TargetSpec("RGBA32F", size=tiles))
    graph.declare(DOF_NEIGHBORS, TargetSpec("RGBA32F", size=tiles))
    graph.add(DofNearDepthNode(name="dof_near_depth", reads=(Z_PASS,), writes=(DOF_DEPTH,)))
    _plan_tiles(
        graph,
        "dof",
        DofTilesNode,
        DOF_DEPTH,
        (DOF_TILES, DOF_NEIGHBORS),
        lens=lens,
        options=options,
    )
    graph.declare(DOF_COLOR, TargetSpec("RGBA32F"))
    graph.add(
        DofGatherNode(
            name="dof_gather",
            reads=(graph.color_output, DOF_DEPTH, DOF_NEIGHBORS),
            writes=(DOF_COLOR,),
            lens=lens,
            options=options,
        )
    )
    graph.color_output = DOF_COLOR


def plan_post(graph, frame, settings):
    """POST_RULE: the effects that are on, from graph.color_output on. The reconstructed motion
    blur and the gathered depth of field first (each motion step's own: a post-only graph has
    none), then bloom, exposure, outlines and the grade into POST_COLOR (over a frame drawn in
    motion steps, once, over their sum), then the viewport's trail."""
    if settings.motion_velocity is not None and frame is not None:
        _plan_motion(graph, settings.motion_velocity)
    lens = frame.dof_lens if frame is not None else None
    if lens is not None:
        _plan_dof_gather(graph, lens, settings.dof_gather)
    if post_enabled(settings):
        _plan_effects(graph, frame, settings)
    if settings.trail_alpha > 0.0:  # the viewport's: last, over the finished frame
        graph.declare(TRAIL_COLOR, TargetSpec("RGBA32F", persistent=True))
        graph.add(
            TrailNode(
                name="trail",
                reads=(graph.color_output,),
                writes=(TRAIL_COLOR,),
                alpha=settings.trail_alpha,
            )
        )
        graph.color_output = TRAIL_COLOR


def _plan_effects(graph, frame, settings):
    """Bloom, exposure, outlines and grade, into the composite."""
    source = graph.color_output
    reads = [source]
    bloom, image, levels, offset = settings.bloom, "", 0, (0, 0)
    if bloom is not None:
        plan = _plan_thesis if bloom.method == "THESIS" else _plan_dual
        image, levels, offset, bloom_reads = plan(graph, source, bloom)
        reads += bloom_reads
    exposure = settings.auto_exposure
    if exposure is not None:
        graph.declare(EXPOSURE_METER, TargetSpec("RG32F", size=_tile_grid(graph, 4)))
        graph.add(
            ExposureMeterNode(
                name="exposure_meter", reads=(source,), writes=(EXPOSURE_METER,), options=exposure
            )
        )
        reads.append(EXPOSURE_METER)
    outline = settings.outline if frame is not None else None  # a post-only graph has no draws
    if outline is not None:
        _plan_outline(graph, outline)
        reads.append(OUTLINE_MASK)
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
            outline=outline,
            lut=settings.color_lut if settings.color_grade == "LUT" else None,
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
