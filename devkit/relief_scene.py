"""A relief against Cycles' real displacement (issue 10): a 2 m plane of 256 x 256 quads whose
material's Displacement (a Displacement node: Height 0.5 + 0.5 sin(12 x) cos(7 y) of the object
position, Midlevel 0.5, Scale 0.1) Cycles moves for real with Displacement Only; seen at 60
degrees from its normal under a low sun. Lucent draws the same material on the same flat mesh
by parallax occlusion mapping (Displacement Only) or as a bump (Bump Only). With
`height_texels`, the same height baked into an image of that size and read by its UV."""

import math

import bpy
import numpy as np

from devkit.builders import (
    add_camera,
    add_light,
    add_plane,
    empty_scene,
    node_material,
)

SIZE = (192, 128)


def relief_height(x, y):
    """The relief's Height at object position (x, y) of the 2 m plane."""
    return 0.5 + 0.5 * np.sin(12.0 * x) * np.cos(7.0 * y)


def _height_image(texels):
    """relief_height at the texel centres of the plane's uv ((x + 1) / 2), a float image."""
    uv = (np.arange(texels) + 0.5) / texels
    y, x = np.meshgrid(2.0 * uv - 1.0, 2.0 * uv - 1.0, indexing="ij")  # rows bottom-up
    image = bpy.data.images.new(f"relief height {texels}", texels, texels, float_buffer=True)
    image.colorspace_settings.name = "Non-Color"
    pixels = np.ones((texels, texels, 4), np.float32)
    pixels[..., :3] = relief_height(x, y)[..., None]
    image.pixels.foreach_set(pixels.ravel())
    return image


def relief_material(method="DISPLACEMENT", height_texels=None):
    mat = node_material(f"Relief {method} {height_texels}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    coords, split = nodes.new("ShaderNodeTexCoord"), nodes.new("ShaderNodeSeparateXYZ")
    links.new(coords.outputs["Object"], split.inputs[0])

    def math_node(op, a, b):
        node = nodes.new("ShaderNodeMath")
        node.operation = op
        for k, value in enumerate((a, b)):
            if isinstance(value, float):
                node.inputs[k].default_value = value
            else:
                links.new(value, node.inputs[k])
        return node.outputs[0]

    wave_x = math_node("SINE", math_node("MULTIPLY", split.outputs["X"], 12.0), 0.0)
    wave_y = math_node("COSINE", math_node("MULTIPLY", split.outputs["Y"], 7.0), 0.0)
    height = math_node(
        "ADD", math_node("MULTIPLY", math_node("MULTIPLY", wave_x, wave_y), 0.5), 0.5
    )
    if height_texels is not None:
        texture = nodes.new("ShaderNodeTexImage")
        texture.image = _height_image(height_texels)
        texture.extension = "EXTEND"
        height = texture.outputs["Color"]
    displacement = nodes.new("ShaderNodeDisplacement")
    displacement.inputs["Midlevel"].default_value = 0.5
    displacement.inputs["Scale"].default_value = 0.1
    links.new(height, displacement.inputs["Height"])
    links.new(displacement.outputs[0], nodes["Material Output"].inputs["Displacement"])
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.7, 0.6, 0.5, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.8
    mat.displacement_method = method
    return mat


def build(engine, method="DISPLACEMENT", size=SIZE, sun_angle=0.0, height_texels=None):
    """`sun_angle`: the sun's Angle in degrees (0: a point at infinity, hard shadows)."""
    scene = empty_scene(*size, engine=engine)
    add_plane(size=2.0, segments=256, material=relief_material(method, height_texels))
    add_light(
        "SUN",
        energy=3.0,
        rotation=(math.radians(70), 0.0, math.radians(60)),
        angle=math.radians(sun_angle),
    )
    add_camera(location=(0.0, -1.9, 1.1), rotation=(math.radians(60), 0.0, 0.0), lens=40)
    return scene
