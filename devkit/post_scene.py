"""A scene for the post-processing (issue 11: bloom, exposure, grades): two emissive spheres
(radiance 30 and 6) over a grey Lambert floor under a dim sun and a dark world, so the frame
holds light far above 1 beside light far below it. Optional motion: the bright sphere
crossing the frame (x -0.6 m at frame 1 to +0.6 m at frame 3)."""

import math

from .builders import (
    add_camera,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    empty_scene,
    set_world_color,
)
from .motion_scene import move_linearly

SIZE = (128, 72)


def emission_material(name, strength, color=(1.0, 0.9, 0.7)):
    import bpy

    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    emission = nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (*color, 1.0)
    emission.inputs["Strength"].default_value = strength
    mat.node_tree.links.new(emission.outputs[0], nodes["Material Output"].inputs["Surface"])
    return mat


def build(engine="LUCENT", size=SIZE, moving=False):
    scene = empty_scene(*size, engine=engine)
    set_world_color(scene, (0.02, 0.02, 0.03))
    add_plane(size=8.0, material=diffuse_material("Floor", (0.5, 0.5, 0.5)))
    bright = add_sphere(
        radius=0.25,
        segments=32,
        rings=16,
        location=(-0.6, 0.0, 0.4),
        material=emission_material("Bright", 30.0),
        smooth=True,
    )
    add_sphere(
        radius=0.2,
        segments=32,
        rings=16,
        location=(0.8, 0.5, 0.3),
        material=emission_material("Dim", 6.0, (0.4, 0.6, 1.0)),
        smooth=True,
    )
    add_light("SUN", energy=0.5, rotation=(math.radians(50), 0.0, math.radians(20)), angle=0.0)
    add_camera(location=(0.0, -4.0, 1.6), rotation=(math.radians(72), 0.0, 0.0), lens=40)
    if moving:
        move_linearly(bright, ((1, -0.6), (3, 0.6)))
        scene.frame_start, scene.frame_end = 1, 3
        scene.frame_set(2)
    return scene
