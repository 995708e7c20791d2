"""The outlines on the GPU against their float64 twin (reference/outline.py) from the same
geometry buffer, and against the analytic lines of devkit/outline_scene.py: precision (how many
drawn pixels lie on a true line) and recall (how many pixels well inside a true line are drawn).

The twin sees the GPU's own geometry buffer (read back), so only the search's arithmetic
separates them; a pixel whose test sits on a threshold may flip, so they must agree on 99.9 %
of the pixels and, where both draw, to 1e-6."""

import numpy as np
import pytest

from devkit import outline_scene
from devkit.frame_probe import render_targets
from lucent.core.post.post_options import OutlineOptions
from lucent.reference import outline as twin


def _render(options):
    """(geometry (h, w, 4), objects (h, w), mask (h, w), colour before and after the
    composite, the camera) of the outline scene with `options`."""
    channels = {"outline_geometry": 4, "outline_mask": 1, "sample_color[0]": 4, "post_color": 4}
    read, camera, _stats = render_targets(channels, outline_scene.SIZE, outline=options)
    return (
        read["outline_geometry"],
        read["outline_geometry"][..., 3],
        read["outline_mask"][..., 0],
        read["sample_color[0]"],
        read["post_color"],
        camera,
    )


@pytest.mark.parametrize(
    "options",
    [
        OutlineOptions(width=1.5),
        OutlineOptions(width=3.0, creases=False, objects=False),
        OutlineOptions(width=1.0, depth=False, crease_angle=0.3),
    ],
    ids=["all", "depth_only", "objects_and_creases"],
)
def test_outline_gpu_matches_twin(options):
    outline_scene.build()
    geometry, objects, mask, before, after, camera = _render(options)
    inverse = np.linalg.inv(np.asarray(camera.projection_matrix, np.float64))
    expected = twin.outline_mask(geometry, inverse, options, camera.is_orthographic)
    # The octahedral code gives the normals back: the sphere's against its analytic ones.
    centre, radius = outline_scene.SPHERE
    c = outline_scene.to_pixels(centre)
    r = radius * outline_scene.SIZE[0] / outline_scene.ORTHO_SCALE
    h, w = objects.shape
    p = np.stack(np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5), -1)
    d = (p - c) / r
    inside = np.sum(d * d, -1) < 0.8
    analytic = np.concatenate([d, np.sqrt(1.0 - np.sum(d * d, -1, keepdims=True).clip(0, 1))], -1)
    decoded = twin.octahedral_normal(geometry[..., :2])
    cos = np.sum(decoded[inside] * analytic[inside], -1)
    assert inside.sum() > 300 and np.degrees(np.arccos(cos.clip(-1, 1))).max() < 2.0
    agree = np.isclose(mask, expected, atol=1e-6)
    print(f"agree on {100 * agree.mean():.3f} % of the pixels; drawn {int((mask > 0).sum())}")
    assert agree.mean() > 0.999 and (mask > 0).sum() > 100
    colour = np.array([*options.color, 1.0])
    composed = before + (colour - before) * mask[..., None]
    composed[..., 3] = before[..., 3]
    np.testing.assert_allclose(after, composed, atol=1e-5)


@pytest.mark.parametrize("width", [1.5, 3.0])
def test_outlines_follow_the_analytic_lines(width):
    """Precision and recall against the true lines: the sphere's circle and the cube's
    projected edges (silhouettes on the object's side, Width wide; creases straddled). A drawn
    pixel (coverage > 1/2) counts as right within 1 px of its band; a pixel counts as missed
    if it lies 0.25 px or more inside its band and is not drawn. Measured: precision 1.000 at
    both widths, recall 0.993 at 1.5 px and 1.000 at 3 px."""
    outline_scene.build(width)
    _geometry, objects, mask, _before, _after, _camera = _render(OutlineOptions(width=width))
    shape = mask.shape
    sphere_centre, radius = outline_scene.SPHERE
    centre = outline_scene.to_pixels(sphere_centre)
    r = radius * outline_scene.SIZE[0] / outline_scene.ORTHO_SCALE
    p = np.stack(np.meshgrid(np.arange(shape[1]) + 0.5, np.arange(shape[0]) + 0.5), -1)
    inside_sphere = r - np.linalg.norm(p - centre, axis=-1)  # > 0 inside, distance to circle
    edges = outline_scene.cube_edges()
    silhouette = outline_scene.distance_to_segments(
        [(a, b) for a, b, kind in edges if kind == "silhouette"], shape
    )
    crease = outline_scene.distance_to_segments(
        [(a, b) for a, b, kind in edges if kind == "crease"], shape
    )
    on_object = objects >= 0

    # The band each line covers (distance from it), with 1 px of slack / 0.25 px inside it.
    def bands(slack):
        return on_object & (
            ((inside_sphere > -slack) & (inside_sphere < width + slack))
            | (silhouette < width + slack)
            | (crease < 0.5 * width + slack)
        )

    drawn = mask > 0.5
    precision = (drawn & bands(1.0)).sum() / drawn.sum()
    core = bands(-0.25)
    recall = (drawn & core).sum() / core.sum()
    print(f"width {width}: precision {precision:.3f}, recall {recall:.3f}, drawn {drawn.sum()}")
    assert precision > 0.97 and recall > 0.97
