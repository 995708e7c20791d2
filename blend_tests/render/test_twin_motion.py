"""Motion blur reconstructed from one frame (McGuire et al. 2012; shaders/post/velocity_*.glsl,
motion_tiles_frag.glsl, motion_reconstruct_frag.glsl) against its float64 twin
(reference/motion.py) from the same frame and motion buffer; the motion buffer against the
exact motion of a panning orthographic camera; the final render against the accumulation it
approximates (devkit/motion_scene.py)."""

import math

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_cube, add_light, diffuse_material
from devkit.frame_probe import render_targets
from devkit.motion_scene import SIZE, build, move_linearly
from devkit.render_io import render_passes
from lucent.frame_motion import shutter_motion
from lucent.reference import motion as twin

LUMA = np.array([0.2126, 0.7152, 0.0722])


class _FrameSetter:
    """engine.frame_set outside a render (the scene's own)."""

    def __init__(self, scene):
        self.scene = scene

    def frame_set(self, frame, subframe):
        self.scene.frame_set(frame, subframe=subframe)


def _velocity(scene, size):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    return shutter_motion(_FrameSetter(scene), depsgraph, *size, None)


def test_motion_reconstruction_matches_twin():
    scene = build("LUCENT")
    scene.lucent.aa_samples = 1
    velocity = _velocity(scene, SIZE)
    read, _camera, _stats = render_targets(
        {"sample_color[0]": 4, "motion_buffer": 4, "motion_tiles": 4, "motion_color": 4},
        SIZE,
        motion_velocity=velocity,
    )
    motion = read["motion_buffer"]
    assert np.abs(motion[..., 0]).max() > 15.0  # the sphere's 17.8 px
    tiles = twin.tile_max(motion, velocity.max_blur)
    np.testing.assert_allclose(read["motion_tiles"][..., :2], tiles, atol=1e-6)
    expected = twin.reconstruct(read["sample_color[0]"], motion, velocity.max_blur, 15)
    error = np.abs(read["motion_color"] - expected).max() / np.abs(expected).max()
    print(f"reconstruction against its twin: {error:.2e} of the peak")
    assert error < 1e-5


def test_the_motion_buffer_holds_the_cameras_motion(scene):
    """A still cube under an orthographic camera panning 0.6 m in x over the shutter (Center,
    0.5 of a frame at 1.2 m a frame): every pixel of the cube moves by -0.6 / 4 * 64 = -9.6 px."""
    scene.render.resolution_x = scene.render.resolution_y = 64
    add_cube(size=2.0, material=diffuse_material())
    add_light("SUN", energy=2.0)
    camera = add_camera(location=(0, 0, 10), ortho_scale=4.0)
    move_linearly(camera, ((1, -1.2), (3, 1.2)))
    scene.frame_set(2)
    scene.render.use_motion_blur, scene.render.motion_blur_shutter = True, 0.5
    velocity = _velocity(scene, (64, 64))
    read, _camera, _stats = render_targets({"motion_buffer": 4}, (64, 64), motion_velocity=velocity)
    motion = read["motion_buffer"]
    cube = motion[..., 2] < 100.0
    assert cube.sum() > 500
    np.testing.assert_allclose(motion[cube, 0], -9.6, atol=1e-3)
    np.testing.assert_allclose(motion[cube, 1], 0.0, atol=1e-3)
    np.testing.assert_allclose(motion[cube, 2], 9.0, atol=1e-4)  # the cube's top, 9 m ahead
    assert math.isclose(scene.frame_current, 2) and scene.frame_subframe == 0.0


@pytest.mark.slow
def test_the_reconstruction_approximates_the_accumulation(tmp_path):
    """Final renders (F12's path): against 16 shutter steps of 64 samples, measured 1.87 % mean
    |dY| / mean Y at 8 samples (no motion blur: 3.49 %). One frame, blurred along its motion:
    what the sphere hides at the frame's instant stays hidden (the filter's known limit)."""
    images = {}
    for label, method, blur, samples in (
        ("accumulate", "ACCUMULATE", True, 64),
        ("reconstruct", "RECONSTRUCT", True, 8),
        ("none", "ACCUMULATE", False, 8),
    ):
        bpy.ops.wm.read_homefile(use_empty=True)
        scene = build("LUCENT", use_motion_blur=blur)
        scene.lucent.aa_samples = samples
        scene.lucent.motion_blur_method = method
        scene.render.filter_size = 0.0
        images[label] = render_passes(scene, tmp_path, label)["Combined"][..., :3] @ LUMA
        assert scene.frame_current == 2 and scene.frame_subframe == 0.0
    reference = images.pop("accumulate")
    errors = {k: float(np.abs(v - reference).mean() / reference.mean()) for k, v in images.items()}
    print(errors)
    assert errors["reconstruct"] < 0.7 * errors["none"]


def test_the_viewport_extrapolates_the_motion_from_the_frame_before(tmp_path):
    """In playback the viewport takes the shutter's motion from its redraw of the frame before
    (linear motion here: exact), so its frame 2 after frame 1 is F12's frame 2; a redraw that
    is not a frame step later (a jump, a still scene) has no blur."""
    from types import SimpleNamespace

    from devkit.gpu_probe import run_on_gpu
    from lucent.viewport import ViewportSession

    scene = build("LUCENT", size=(64, 32))
    scene.lucent.aa_samples = scene.lucent.viewport_aa_samples = 1
    scene.lucent.motion_blur_method = "RECONSTRUCT"
    scene.render.filter_size = 0.0
    f12 = render_passes(scene, tmp_path, "f12")["Combined"][::-1]
    session = ViewportSession()

    def draw(frame):
        scene.frame_set(frame)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        camera = scene.camera.evaluated_get(depsgraph)
        region = SimpleNamespace(width=64, height=32)
        region_data = SimpleNamespace(
            view_matrix=camera.matrix_world.normalized().inverted(),
            window_matrix=camera.calc_matrix_camera(depsgraph, x=64, y=32),
        )

        def job():
            session.update(depsgraph)
            return session.render_view(depsgraph, region, region_data).read_color()

        return run_on_gpu(job)

    try:
        sharp = draw(1)
        blurred = draw(2)
        jumped = draw(2)  # the same frame again: no step, no blur
    finally:
        run_on_gpu(session.free)
    np.testing.assert_allclose(blurred, f12, atol=1e-4)
    assert np.abs(jumped - blurred).max() > 0.05 and np.abs(sharp - jumped).max() > 0.05
