"""The gathered depth of field (shaders/post/dof_gather_frag.glsl) on the GPU against its
float64 twin (reference/dof_gather.py) from the same pinhole frame and depth, disc and
pentagon; the aperture's shape test against the lens's own points; the gather against the
jittered-aperture accumulation it approximates (devkit/dof_scene.py)."""

import bpy
import numpy as np
import pytest

from devkit.dof_scene import build
from devkit.frame_probe import render_targets
from devkit.render_io import render_passes
from lucent.core.camera_lens import LensData
from lucent.core.post.dof_pass import coc_scale, dof_pattern
from lucent.core.post.post_options import DofGatherOptions
from lucent.reference import dof_gather as twin

LUMA = np.array([0.2126, 0.7152, 0.0722])
SIZE = (96, 60)


@pytest.mark.parametrize("blades", [0, 5])
def test_dof_gather_gpu_matches_twin(blades):
    scene = build("LUCENT", size=SIZE, blades=blades)
    scene.lucent.aa_samples = 1
    options = DofGatherOptions(points=32, max_size=12.0)
    read, camera, _stats = render_targets(
        {"sample_color[0]": 4, "z_pass": 1, "dof_tiles": 4, "dof_color": 4},
        SIZE,
        dof_gather=options,
    )
    from lucent.snapshot.camera import camera_lens

    lens = camera_lens(scene.camera.evaluated_get(bpy.context.evaluated_depsgraph_get()))
    params = (coc_scale(lens, camera, SIZE[0]), lens.focus_distance, 0.0, options.max_size)
    shape = (lens.blades, lens.rotation, lens.ratio)
    depth = read["z_pass"][..., 0]
    tiles = twin.coc_tiles(twin.near_depth(depth), params, int(options.max_size))
    assert tiles.max() > 2.0  # the near sphere's blur reaches its tile's neighbours
    # The tiles before their neighbourhoods: each tile's own largest circle.
    own = read["dof_tiles"][..., 0]
    assert np.all(own <= tiles + 1e-4) and np.isclose(own.max(), tiles.max(), rtol=1e-4)
    expected = twin.gather(read["sample_color[0]"], depth, dof_pattern(lens, 32), params, shape)
    error = np.abs(read["dof_color"] - expected).max(axis=-1) / np.abs(expected).max()
    print(f"blades {blades}: {100 * (error < 1e-5).mean():.2f} % of pixels within 1e-5")
    assert (error < 1e-5).mean() > 0.999


@pytest.mark.parametrize("blades", [0, 3, 5, 6])
def test_the_shape_test_holds_the_lens_points(blades):
    """Every point of the lens's shape (the accumulation's) is within distance 1 of its
    centre by shape_distance, and the shape's edge is reached (the farthest above 0.97). The
    polygon's points are moved by minus their mean (camera_lens.aperture_offsets): 1e-4 of
    the radius for even blades, a few % for odd ones."""
    lens = LensData(aperture_radius=1.0, focus_distance=1.0, blades=blades, rotation=0.4)
    points = dof_pattern(lens, 512)
    reach = twin.shape_distance(points, blades, 0.4, 1.0)
    assert reach.max() <= 1.0 + (0.06 if blades % 2 else 1e-3)
    assert reach.max() > 0.97


@pytest.mark.slow
def test_the_gather_approximates_the_accumulation(tmp_path):
    """Against the jittered aperture at 256 samples (its exact mode): measured 0.74 % mean
    |dY| / mean Y at 8 samples (the pinhole 3.22 %)."""
    errors = {}
    for label, method, samples in (
        ("accumulate", "ACCUMULATE", 256),
        ("gather", "GATHER", 8),
        ("pinhole", None, 8),
    ):
        bpy.ops.wm.read_homefile(use_empty=True)
        scene = build("LUCENT", use_dof=method is not None)
        scene.lucent.aa_samples = samples
        if method is not None:
            scene.lucent.dof_method = method
        errors[label] = render_passes(scene, tmp_path, label)["Combined"][..., :3] @ LUMA
    reference = errors.pop("accumulate")
    errors = {k: float(np.abs(v - reference).mean() / reference.mean()) for k, v in errors.items()}
    print(errors)
    assert errors["gather"] < 0.02 and errors["gather"] < 0.5 * errors["pinhole"]
