"""The scene at other times than the frame's, for F12 renders: motion blur's time steps and
shutter (core/motion_blur.py), and the frames before and after that the Vector pass reads
(RenderEngine.frame_set; the frame is put back afterwards)."""

import numpy as np

from .core.motion_blur import MotionStep, frame_and_subframe, motion_steps, shutter_interval
from .core.post.post_options import MotionVelocity, motion_velocity, reconstructs_motion
from .snapshot.builder import instance_matrices
from .snapshot.camera import camera_from_object


def shutter_motion(engine, depsgraph, width, height, rect):
    """Where each object and the camera are at the shutter's opening and closing (the scene
    evaluated at those times, matrices only), for motion blur by reconstruction; the frame is
    put back afterwards."""
    render = depsgraph.scene.render
    offsets = shutter_interval(render.motion_blur_shutter, render.motion_blur_position)
    (opened, vp_open), (closed, vp_close) = _scene_at(
        engine, depsgraph, offsets, width, height, rect
    )
    instances = {key: (m, closed.get(key, m)) for key, m in opened.items()}
    frame_time = -offsets[0] / (offsets[1] - offsets[0])  # the shutter is open: its length > 0
    return motion_velocity(depsgraph.scene.lucent, instances, vp_open, vp_close, frame_time)


def vector_motion(engine, depsgraph, width, height):
    """The Vector pass's motion: the scene a frame before (as the opening) and a frame after
    (as the closing), with the whole frame's view-projections (a tile crops them)."""
    full = (0, 0, width, height)
    (before, vp_before), (after, vp_after) = _scene_at(
        engine, depsgraph, (-1.0, 1.0), width, height, full
    )
    instances = {key: (m, after.get(key, m)) for key, m in before.items()}
    return MotionVelocity(instances, vp_before, vp_after)


def _scene_at(engine, depsgraph, offsets, width, height, rect) -> list:
    """[(instance matrices, the camera's view-projection)] with the scene evaluated at the
    frame plus each offset (frames); the frame is put back afterwards."""
    scene = depsgraph.scene
    frame = scene.frame_current
    seen = []
    try:
        for offset in offsets:
            engine.frame_set(*frame_and_subframe(frame, offset))
            camera_object = scene.camera.evaluated_get(depsgraph) if scene.camera else None
            camera = camera_from_object(depsgraph, camera_object, width, height, rect)
            view_projection = np.asarray(camera.projection_matrix) @ camera.view_matrix
            seen.append((instance_matrices(depsgraph), view_projection))
    finally:
        engine.frame_set(frame, 0.0)
    return seen


def frame_motion_steps(scene, samples: int, *, reconstruct: bool = True):
    """(the frame's MotionSteps, warnings): one step at the frame without Motion Blur or
    with it reconstructed (`reconstruct` False: a reconstructing frame in steps too)."""
    render = scene.render
    if (
        not render.use_motion_blur
        or render.motion_blur_shutter <= 0.0
        or (reconstruct and reconstructs_motion(render, scene.lucent))
    ):
        return [MotionStep(0.0, max(int(samples), 1), 1.0)], []
    curve_mapping = render.motion_blur_shutter_curve
    curve_mapping.initialize()
    curve = curve_mapping.curves[0]
    steps = motion_steps(
        samples,
        render.motion_blur_shutter,
        render.motion_blur_position,
        scene.lucent.motion_blur_steps,
        curve=lambda x: curve_mapping.evaluate(curve, x),
    )
    warnings = []
    if len(steps) < 4:
        warnings.append(
            f"motion blur over {len(steps)} time step(s): raise Render Samples for a smoother "
            "blur (each step takes its share of them)"
        )
    return steps, warnings
