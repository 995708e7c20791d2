"""A scene of many point lights for scripts/light_scaling.py: a 30 m floor with a 5 x 5 grid
of spheres, `count` point lights scattered over it whose powers add up to the same total at
any count (many small lights: a street, a city, a party), the first `shadowed` casting
shadows, and a camera looking across it."""

import math

import bpy
import numpy as np

from devkit.builders import add_camera, add_light, add_plane, add_sphere, diffuse_material

TOTAL_POWER = 3000.0  # W, shared by the lights


def build(scene, count, shadowed=0, seed=1):
    add_plane(size=30.0, material=diffuse_material("Floor", (0.8, 0.8, 0.8)))
    rng = np.random.default_rng(seed)
    for i, (x, y) in enumerate(
        np.stack(np.meshgrid(*[np.linspace(-8, 8, 5)] * 2), -1).reshape(-1, 2)
    ):
        color = tuple(rng.uniform(0.2, 0.9, 3))
        add_sphere(radius=1.0, location=(x, y, 1.0), material=diffuse_material(f"S{i}", color))
    for i in range(count):
        x, y = rng.uniform(-14, 14, 2)
        add_light(
            "POINT",
            energy=TOTAL_POWER / count,
            location=(x, y, float(rng.uniform(0.5, 2.5))),
            color=tuple(rng.uniform(0.4, 1.0, 3)),
            name=f"L{i}",
            use_shadow=i < shadowed,
        )
    add_camera(location=(0.0, -22.0, 14.0), rotation=(math.radians(58), 0.0, 0.0))
    bpy.context.view_layer.update()
    return scene
