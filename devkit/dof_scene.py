"""Depth of field against Cycles (issue 11, point 2): three Lambert spheres 1, 2 and 6 m ahead
under a sun, against a dark grey world, the camera focused on the middle one (its Focus
Object) at f/1.4 with an 85 mm lens, so the near and far spheres are blurred over discs of 3
to 5 pixels of this 128 x 80 frame (a 1920-wide one: 45 to 70). Only Blender's own camera
settings drive it."""

import math

from .builders import (
    add_camera,
    add_light,
    add_sphere,
    diffuse_material,
    empty_scene,
    set_world_color,
)

SIZE = (128, 80)
# (x, distance, z, radius): overlapping on the screen, so edges blur over other spheres too.
SPHERES = ((-0.08, 1.0, -0.02, 0.07), (0.05, 2.0, 0.0, 0.15), (0.55, 6.0, 0.2, 0.5))


def build(engine, size=SIZE, fstop=1.4, blades=0, use_dof=True):
    """The scene for `engine`; `use_dof` False: the same camera without depth of field."""
    scene = empty_scene(*size, engine=engine)
    set_world_color(scene, (0.08, 0.08, 0.08))
    colours = ((0.8, 0.3, 0.2), (0.3, 0.7, 0.3), (0.25, 0.35, 0.8))
    focus = None
    for (x, y, z, radius), colour in zip(SPHERES, colours, strict=True):
        sphere = add_sphere(
            radius=radius,
            segments=48,
            rings=24,
            location=(x, y, z),
            material=diffuse_material(f"Sphere {y}", colour),
            smooth=True,
        )
        focus = sphere if y == 2.0 else focus
    add_light("SUN", energy=3.0, rotation=(math.radians(40), 0.0, math.radians(30)), angle=0.0)
    camera = add_camera(location=(0.0, 0.0, 0.0), rotation=(math.radians(90), 0.0, 0.0), lens=85)
    dof = camera.data.dof
    dof.use_dof = use_dof
    dof.focus_object = focus
    dof.aperture_fstop = fstop
    dof.aperture_blades = blades
    return scene
