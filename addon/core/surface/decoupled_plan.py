"""Shading decoupled from anti-aliasing (issue 12 point 2; Render > Sampling > Shade: Once a
Pixel): the surfaces are shaded once, at pixel centres, and each AA sample draws only which
surface it sees (the geometry buffer: view normal, depth, object) at its own jitter; a
resolve pass then gives each sample the colour of the pixel centre nearby that saw the same
surface, as subpixel reconstruction anti-aliasing does (Chajdas, McGuire and Luebke,
"Subpixel Reconstruction Antialiasing for Deferred Shading", I3D 2011), and the samples are
averaged. Edges keep every sample's coverage; what is lost is the shading's variation
inside a pixel (texture detail, specular highlights), measured in docs/BENCHMARKS.md
section 10."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec
from .surface_plan import ACCUMULATION, SCENE_DEPTH, plan_sample, sample_color

DECOUPLED_CENTRE = "decoupled_centre"  # the geometry buffer at pixel centres
DECOUPLED_SAMPLE = "decoupled_sample"  # one sample's geometry buffer


@dataclass(frozen=True, kw_only=True)
class DecoupledGeometryNode(PassNode):
    """The geometry buffer at pixel centres, beside the frame's one shading."""

    kind = "decoupled_geometry"
    offset: tuple = (0.0, 0.0)


@dataclass(frozen=True, kw_only=True)
class DecoupledSampleNode(PassNode):
    """One AA sample's geometry buffer, resolved against the shaded centres into the
    accumulation (its first sample overwrites it)."""

    kind = "decoupled_sample"
    offset: tuple
    weight: float
    first: bool


def decouples(frame, settings, camera) -> bool:
    """Shading once a pixel where it is asked for and exact in its kind: more than one
    sample, no samples through a lens (each would see from another point than the centres;
    a gathered depth of field looks through the lens's centre), no screen-space shadow
    masks (drawn per sample)."""
    through_lens = camera.lens is not None and frame.dof_lens is None
    return (
        settings.aa_shading == "PIXEL"
        and len(frame.sample_offsets) > 1
        and not through_lens
        and frame.volumes is None
        and frame.planar is None
    )


def plan_decoupled_sample(graph, frame, settings, sample, reads=(), masks=()):
    if sample == 0:
        plan_sample(graph, frame, settings, 0, reads, masks, shaded_once=True)
        graph.declare(DECOUPLED_CENTRE, TargetSpec("RGBA32F"))
        graph.add(
            DecoupledGeometryNode(
                name="decoupled_centre", writes=(DECOUPLED_CENTRE, SCENE_DEPTH), sample=0
            )
        )
    graph.declare(DECOUPLED_SAMPLE, TargetSpec("RGBA32F"))
    graph.declare(ACCUMULATION, TargetSpec("RGBA32F"))
    graph.add(
        DecoupledSampleNode(
            name=f"decoupled[{sample}]",
            reads=(sample_color(0), DECOUPLED_CENTRE) + (() if sample == 0 else (ACCUMULATION,)),
            writes=(DECOUPLED_SAMPLE, SCENE_DEPTH, ACCUMULATION),
            sample=sample,
            offset=tuple(float(v) for v in frame.sample_offsets[sample]),
            weight=1.0 / graph.samples,
            first=sample == 0,
        )
    )
    graph.color_output = ACCUMULATION
