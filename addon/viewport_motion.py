"""What the viewport carries from one redraw to the next during playback (a redraw one frame
step after the last): the reconstructed motion blur's motion (core/post/motion_pass.py) — the
viewport cannot evaluate the scene at other times, so each object's and the camera's motion
over the shutter is extrapolated from the redraw of the frame before (linear in the matrices:
exact for linear motion, as EEVEE's viewport motion blur takes it from the previous frame) —
and the auto exposure's adaptation over the frame's time."""

import math
from dataclasses import dataclass, replace

import numpy as np

from .core.post.post_options import MotionVelocity

SHUTTER_OPENING = {"START": 0.0, "CENTER": -0.5, "END": -1.0}  # of the shutter, in frames


@dataclass
class Moment:
    """What a redraw saw: its frame, each instance's matrix, the camera's view-projection."""

    frame: float
    instances: dict  # motion_key -> (4, 4)
    view_projection: np.ndarray


def moment_of(scene, snapshot, camera) -> Moment:
    return Moment(
        frame=scene.frame_current + scene.frame_subframe,
        instances={i.motion_key: np.asarray(i.matrix_world) for i in snapshot.instances},
        view_projection=np.asarray(camera.projection_matrix) @ camera.view_matrix,
    )


def extrapolated_motion(scene, before: Moment, now: Moment):
    """MotionVelocity over the shutter from the motion between two redraws one frame step
    apart; None where motion blur is off, accumulated, or the redraws are not a step apart."""
    render, props = scene.render, scene.lucent
    if not render.use_motion_blur or props.motion_blur_method != "RECONSTRUCT":
        return None
    step = now.frame - before.frame
    if abs(step - scene.frame_step) > 1e-6 or step <= 0.0:
        return None
    shutter = render.motion_blur_shutter
    opening = SHUTTER_OPENING[render.motion_blur_position] * shutter

    def at(current, previous, t):
        return current + (current - previous) * (t / step)

    instances = {
        key: (
            at(m, before.instances.get(key, m), opening),
            at(m, before.instances.get(key, m), opening + shutter),
        )
        for key, m in now.instances.items()
    }
    vp, vp_before = now.view_projection, before.view_projection
    return MotionVelocity(
        instances=instances,
        view_projection_open=at(vp, vp_before, opening),
        view_projection_close=at(vp, vp_before, opening + shutter),
        samples=int(props.motion_samples),
        max_blur=int(props.motion_max_blur),
    )


def adapting(scene, settings, before: Moment, now: Moment, previous_ev: float):
    """The auto exposure adapting from the last redraw's, over a frame step's time at the
    scene's frame rate; any other redraw (an edit, a jump) takes the frame's own exposure."""
    step = now.frame - before.frame
    fps = scene.render.fps / max(scene.render.fps_base, 1e-6)
    playing = abs(step - scene.frame_step) <= 1e-6 and step > 0.0
    elapsed = step / fps if playing else math.inf
    return replace(settings.auto_exposure, previous_ev=previous_ev, elapsed=elapsed)
