"""What the viewport carries from one redraw to the next during playback (a redraw one frame
step after the last): the reconstructed motion blur's motion (core/post/motion_pass.py) — the
viewport cannot evaluate the scene at other times, so each object's and the camera's motion
over the shutter is extrapolated from the redraw of the frame before (linear in the matrices:
exact for linear motion, as EEVEE's viewport motion blur takes it from the previous frame) —
and the auto exposure's adaptation over the frame's time."""

import math
from dataclasses import dataclass, replace

import numpy as np

from .core.motion_blur import frames_per_second, shutter_interval
from .core.post.post_options import motion_velocity, reconstructs_motion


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


def playback_step(scene, before: Moment, now: Moment) -> float | None:
    """The frames between two redraws where the second is the scene's next frame (playback),
    else None (an edit, a jump, the same frame again)."""
    step = now.frame - before.frame
    return step if step > 0.0 and abs(step - scene.frame_step) <= 1e-6 else None


def extrapolated_motion(scene, before: Moment, now: Moment):
    """MotionVelocity over the shutter from the motion between two redraws one frame step
    apart; None where motion blur is off, accumulated, or the redraws are not a step apart."""
    render, props = scene.render, scene.lucent
    step = playback_step(scene, before, now)
    if step is None or not reconstructs_motion(render, props):
        return None
    opening, closing = shutter_interval(render.motion_blur_shutter, render.motion_blur_position)

    def at(current, previous, t):
        return current + (current - previous) * (t / step)

    instances = {}
    for key, m in now.instances.items():
        previous = before.instances.get(key, m)
        instances[key] = (at(m, previous, opening), at(m, previous, closing))
    vp, vp_before = now.view_projection, before.view_projection
    return motion_velocity(props, instances, at(vp, vp_before, opening), at(vp, vp_before, closing))


def adapting(scene, settings, before: Moment, now: Moment, previous_ev: float):
    """The auto exposure adapting from the last redraw's, over a frame step's time at the
    scene's frame rate; any other redraw (an edit, a jump) takes the frame's own exposure."""
    step = playback_step(scene, before, now)
    elapsed = math.inf if step is None else step / frames_per_second(scene.render)
    return replace(settings.auto_exposure, previous_ev=previous_ev, elapsed=elapsed)
