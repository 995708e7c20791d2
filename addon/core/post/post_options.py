"""What the post-processing passes read (pure Python): the settings as the frame's planning
sees them, only those of the effects that are on (docs/POST.md)."""

from dataclasses import dataclass, replace


@dataclass(frozen=True, eq=False)
class LutData:
    """A LUT image for the grade: its values as stored ((N, N^2, 4), rows bottom-up; a strip of
    N slices of N x N, blue choosing the slice), keyed by its content."""

    key: str
    values: object


def lut_problem(width: int, height: int) -> str | None:
    """Why an image of this size is not a LUT strip, or None."""
    if height < 2 or width != height * height:
        return f"{width} x {height} is not a LUT strip (N^2 x N, e.g. 256 x 16 or 1024 x 32)"
    return None


def lut_message(image) -> str | None:
    """Why the LUT grade of `image` (a Blender image or None) draws nothing, or None: the
    panel's note and the render's warning."""
    if image is None:
        return "choose a LUT image"
    problem = lut_problem(*image.size)
    return f"{image.name}: {problem}" if problem else None


@dataclass(frozen=True)
class BloomOptions:
    """DUAL: the 13-tap chain (reference/bloom.py dual_bloom); THESIS: the 1/16 box and 7 x 7
    Gaussian of thesis 7.3.3. Threshold and Strength both read; Knee, Clamp, Size and Scatter
    the dual chain only; kernel_2d the thesis chain only."""

    method: str = "DUAL"
    threshold: float = 1.0  # brightness max(r, g, b) above which light blooms (B2: THESIS)
    strength: float = 0.1  # share of the highlights spread (S2: THESIS)
    tint: tuple = (1.0, 1.0, 1.0)
    knee: float = 0.5  # the soft threshold's half-width, in thresholds
    maximum: float = 0.0  # brightness clamp of the highlights (0: none)
    size: float = 0.5  # the chain's reach, as a share of the frame's smaller side
    scatter: bool = True  # take the spread light out where it was (the frame's light kept)
    kernel_2d: bool = False  # the 49-tap pass instead of two 7-tap ones (the same image)


@dataclass(frozen=True)
class ExposureOptions:
    """Auto exposure from the frame's own log luminance (reference/exposure.py): the mean of
    log2 luminance between two percentiles is brought to middle grey, plus compensation,
    within [min_ev, max_ev]."""

    low_percent: float = 10.0
    high_percent: float = 90.0
    compensation: float = 0.0  # EV added to the metered exposure
    min_ev: float = -10.0
    max_ev: float = 10.0
    # Adaptation (the viewport's, in playback: reference/exposure.py adapted_ev): rates (1/s)
    # from a dark to a bright scene (the exposure falls) and back; the exposure of the redraw
    # before and the seconds since. None: the frame's own exposure (final renders).
    speed_up: float = 3.0
    speed_down: float = 1.0
    previous_ev: float | None = None
    elapsed: float = 0.0


@dataclass(frozen=True)
class OutlineOptions:
    """Lines where the geometry changes (reference/outline.py): between objects (and the
    background), at a surface's folds and silhouettes (depth off its tangent plane by more
    than depth_threshold of the depth), at creases (normals more than crease_angle apart)."""

    width: float = 1.5  # pixels
    color: tuple = (0.0, 0.0, 0.0)
    objects: bool = True
    depth: bool = True
    creases: bool = True
    crease_angle: float = 0.7853981633974483  # radians (45 degrees)
    depth_threshold: float = 0.02


@dataclass(frozen=True)
class DofGatherOptions:
    """Depth of field gathered from one pinhole frame (reference/dof_gather.py) instead of
    the jittered aperture: `points` of the aperture's shape per pixel, out to `max_size` px."""

    points: int = 48
    max_size: float = 32.0  # the largest circle of confusion gathered, in pixels


@dataclass(frozen=True, eq=False)
class MotionVelocity:
    """Motion blur by reconstruction from one frame (reference/motion.py): where each object
    and the camera are at the shutter's opening and closing."""

    instances: dict  # InstanceData.motion_key -> (world matrix at opening, at closing)
    view_projection_open: object  # (4, 4): the camera's at the opening
    view_projection_close: object
    samples: int = 15  # along the largest motion near each pixel
    max_blur: int = 32  # pixels: the longest half-motion, and the tiles' size
    # Where the frame itself is in the shutter (0 its opening, 1 its closing): Position
    # Center's 0.5; what is between goes through the frame's own matrices (shutter_time.py).
    frame_time: float = 0.5


def reconstructs_motion(render, props) -> bool:
    """Whether Motion Blur is on and drawn by reconstruction (Method Reconstruct)."""
    return (
        render.use_motion_blur
        and render.motion_blur_shutter > 0.0
        and props.motion_blur_method == "RECONSTRUCT"
    )


def motion_velocity(props, instances, view_projection_open, view_projection_close, frame_time=0.5):
    """MotionVelocity with scene.lucent's Samples and Max Blur."""
    return MotionVelocity(
        instances=instances,
        view_projection_open=view_projection_open,
        view_projection_close=view_projection_close,
        samples=int(props.motion_samples),
        max_blur=int(props.motion_max_blur),
        frame_time=float(frame_time),
    )


def post_enabled(settings) -> bool:
    return (
        settings.bloom is not None
        or settings.auto_exposure is not None
        or settings.color_grade != "NONE"
        or settings.outline is not None
    )


def without_post(settings):
    """`settings` for a part of a frame whose post passes run once over the parts' sum
    (motion blur's time steps, the viewport's progressive redraws)."""
    return replace(settings, bloom=None, auto_exposure=None, color_grade="NONE", outline=None)


def read_dof_gather(props):
    """DofGatherOptions where the camera's depth of field is gathered, else None."""
    if props.dof_method != "GATHER":
        return None
    return DofGatherOptions(int(props.dof_gather_points), float(props.dof_max_size))


# Each option's scene.lucent property and how its value becomes the option's, and which
# options each method reads: the one rule both read_bloom and the panel (ui_post.py) follow.
BLOOM_PROPERTIES = {
    "threshold": ("bloom_threshold", float),
    "knee": ("bloom_knee", float),
    "maximum": ("bloom_clamp", float),
    "strength": ("bloom_strength", float),
    "size": ("bloom_size", float),
    "tint": ("bloom_tint", lambda v: tuple(float(c) for c in v)),
    "scatter": ("bloom_blend", lambda v: v == "SCATTER"),
    "kernel_2d": ("bloom_kernel", lambda v: v == "FULL_2D"),
}
BLOOM_METHOD_OPTIONS = {
    "DUAL": ("threshold", "knee", "maximum", "strength", "size", "tint", "scatter"),
    "THESIS": ("threshold", "strength", "tint", "kernel_2d"),
}


def bloom_properties(method: str) -> list:
    """The scene.lucent properties `method` reads, in panel order."""
    return [BLOOM_PROPERTIES[option][0] for option in BLOOM_METHOD_OPTIONS[method]]


def read_bloom(props):
    """BloomOptions from scene.lucent (only what its method reads), or None when off."""
    if not props.bloom:
        return None
    method = props.bloom_method
    values = {}
    for option in BLOOM_METHOD_OPTIONS[method]:
        name, convert = BLOOM_PROPERTIES[option]
        values[option] = convert(getattr(props, name))
    return BloomOptions(method=method, **values)


def read_exposure(props):
    """ExposureOptions from scene.lucent, or None when auto exposure is off."""
    if not props.auto_exposure:
        return None
    low, high = sorted((float(props.exposure_low_percent), float(props.exposure_high_percent)))
    low_ev, high_ev = sorted((float(props.exposure_min_ev), float(props.exposure_max_ev)))
    return ExposureOptions(
        low,
        high,
        float(props.exposure_compensation),
        low_ev,
        high_ev,
        speed_up=float(props.exposure_speed_up),
        speed_down=float(props.exposure_speed_down),
    )


def read_outline(props):
    """OutlineOptions from scene.lucent, or None when outlines are off."""
    if not props.outline:
        return None
    return OutlineOptions(
        width=float(props.outline_width),
        color=tuple(float(c) for c in props.outline_color),
        objects=bool(props.outline_objects),
        depth=bool(props.outline_depth),
        creases=bool(props.outline_creases),
        crease_angle=float(props.outline_crease_angle),
        depth_threshold=float(props.outline_depth_threshold),
    )
