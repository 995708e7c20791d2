"""Motion blur by sub-frame accumulation (issue 11, point 3; thesis 7.3): the frame's render
samples are spread over the shutter's interval, the scene evaluated at each step's time
(objects, camera, deformation: whatever Blender's depsgraph animates) and drawn with its share
of the samples, and the steps averaged, each weighed by the shutter curve at its time. A frame
depends on its own number and the settings only, so a farm's split range renders each frame
as one process does. Pure Python.

Blender's settings (Render > Motion Blur): Position (Start: the shutter opens on the frame;
Center: around it; End: it closes on it), Shutter (the open interval, in frames) and the
Shutter Curve (the shutter's openness over that interval)."""

from dataclasses import dataclass

POSITIONS = {"START": 0.0, "CENTER": -0.5, "END": -1.0}  # the interval's start, in shutters


def shutter_interval(shutter: float, position: str) -> tuple[float, float]:
    """(opening, closing) of the shutter, in frames from the frame being rendered."""
    opening = POSITIONS[position] * shutter
    return opening, opening + shutter


def frames_per_second(render) -> float:
    """The scene's frame rate (Blender's render.fps / render.fps_base)."""
    return render.fps / max(render.fps_base, 1e-6)


@dataclass(frozen=True)
class MotionStep:
    offset: float  # frames from the frame being rendered
    samples: int  # render samples drawn at this time
    weight: float  # its share of the frame (all steps sum to 1)


def motion_steps(samples: int, shutter: float, position: str, max_steps: int, curve=None):
    """The steps of a frame with `samples` render samples: min(samples, max_steps) times at the
    centres of equal parts of the shutter interval (stratified), the samples shared out as
    evenly as they go, each weighed by its samples times the shutter `curve` (a function of
    the interval's fraction 0..1; None: a box) at its time."""
    samples = max(int(samples), 1)
    count = max(1, min(samples, int(max_steps)))
    start = shutter_interval(shutter, position)[0]
    base, extra = divmod(samples, count)
    steps = []
    for k in range(count):
        fraction = (k + 0.5) / count
        n = base + (1 if k < extra else 0)
        openness = 1.0 if curve is None else max(float(curve(fraction)), 0.0)
        steps.append((start + fraction * shutter, n, n * openness))
    total = sum(w for _o, _n, w in steps)
    if total <= 0.0:  # a curve closed everywhere: a box instead (and a warning upstream)
        total = float(samples)
        steps = [(o, n, float(n)) for o, n, _w in steps]
    return [MotionStep(o, n, w / total) for o, n, w in steps]


def frame_and_subframe(frame: int, offset: float) -> tuple[int, float]:
    """(frame, subframe in [0, 1)) of the time frame + offset, as RenderEngine.frame_set takes it."""
    import math

    time = frame + offset
    whole = math.floor(time)
    return int(whole), float(time - whole)
