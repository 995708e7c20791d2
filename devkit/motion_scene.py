"""Motion blur against Cycles (issue 11, point 3): a Lambert sphere crossing the frame (linear
keys: x from -1.2 m at frame 1 to +1.2 m at frame 3, so 1.2 m a frame) beside a still cube,
under a sun and a grey world, rendered at frame 2 with Blender's Motion Blur (Shutter 0.5,
Position Center unless set). Only Blender's own settings drive it."""

import math

from .builders import (
    add_camera,
    add_cube,
    add_light,
    add_sphere,
    diffuse_material,
    empty_scene,
    set_world_color,
)

SIZE = (128, 64)
SPEED = 1.2  # metres a frame along x


def build(engine, size=SIZE, shutter=0.5, position="CENTER", use_motion_blur=True):
    scene = empty_scene(*size, engine=engine)
    set_world_color(scene, (0.1, 0.1, 0.1))
    sphere = add_sphere(
        radius=0.35,
        segments=48,
        rings=24,
        material=diffuse_material("Moving", (0.8, 0.4, 0.2)),
        smooth=True,
    )
    move_linearly(sphere, ((1, -SPEED), (3, SPEED)))
    still = diffuse_material("Still", (0.3, 0.5, 0.8))
    add_cube(size=0.5, location=(0.6, 1.0, -0.7), material=still)  # below the sphere's path
    add_light("SUN", energy=3.0, rotation=(math.radians(35), 0.0, math.radians(25)), angle=0.0)
    add_camera(location=(0.0, -6.0, 0.0), rotation=(math.radians(90), 0.0, 0.0), lens=50)
    scene.frame_start, scene.frame_end = 1, 3
    scene.frame_set(2)
    render = scene.render
    render.use_motion_blur = use_motion_blur
    render.motion_blur_shutter = shutter
    render.motion_blur_position = position
    return scene


def move_linearly(obj, keys):
    """Key `obj`'s x at each (frame, x), linearly between (its other coordinates kept)."""
    for frame, x in keys:
        obj.location.x = x
        obj.keyframe_insert("location", frame=frame)
    for fcurve in fcurves_of(obj):
        for key in fcurve.keyframe_points:
            key.interpolation = "LINEAR"


def fcurves_of(obj):
    """The object's location F-curves (Blender 5.0 keeps them in the action's layers)."""
    action = obj.animation_data.action
    curves = getattr(action, "fcurves", None)
    if curves is not None and len(curves):
        return list(curves)
    return [
        c
        for layer in action.layers
        for strip in layer.strips
        for bag in strip.channelbags
        for c in bag.fcurves
    ]
