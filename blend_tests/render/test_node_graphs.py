"""Material node graphs compiled to GLSL, against Cycles (max bounces 0): a Base Color from a
Mix (Multiply) of an 8-bit sRGB image and an RGB colour through a node group and a reroute,
an Emission Color from an image through Invert and Gamma, Principled with its default
specular, under a sun. And a node Lucent does not evaluate is named in a warning."""

import bpy
import numpy as np
import pytest

from devkit.builders import (
    add_camera,
    add_light,
    add_plane,
    add_sphere,
    empty_scene,
    math_node,
    node_material,
)
from devkit.comparison_scene import render_against_cycles
from devkit.render_io import render_passes

SIZE = (48, 48)


def _image(name, seed, colorspace="sRGB"):
    image = bpy.data.images.new(name, 4, 4, alpha=True)
    image.colorspace_settings.name = colorspace  # before the pixels (it regenerates them)
    pixels = np.ones((4, 4, 4))
    pixels[..., :3] = np.random.default_rng(seed).uniform(0.1, 0.9, (4, 4, 3))
    image.pixels.foreach_set(pixels.astype(np.float32).ravel())
    return image


def _plane_scene(
    material, light=("SUN", {"energy": 2.0, "rotation": (0.5, 0.2, 0.0), "angle": 0.0})
):
    """A scene builder for render_against_cycles: `material()` on a 2 m plane seen from above."""

    def build(engine):
        scene = empty_scene(*SIZE, engine=engine)
        add_plane(size=2.0, material=material())
        add_light(light[0], **light[1])
        add_camera(location=(0, 0, 5), ortho_scale=2.0)
        return scene

    return build


def _compare(tmp_path, build, label, mean, p99_bound, varied=True, cycles_samples=4):
    cycles, lucent, inside = render_against_cycles(build, tmp_path, cycles_samples)
    ref = cycles[..., :3][inside]
    if varied:
        assert ref.std() > 0.05  # the graph really varies across the plane
    err = np.abs(lucent[..., :3][inside] - ref) / ref.mean()
    p99 = np.percentile(err, 99)
    print(f"{label} vs Cycles: mean {100 * err.mean():.3f} %, p99 {100 * p99:.3f} %")
    assert err.mean() < mean and p99 < p99_bound


def _tint_group():
    group = bpy.data.node_groups.new("Tint", "ShaderNodeTree")
    group.interface.new_socket("Color", in_out="INPUT", socket_type="NodeSocketColor")
    group.interface.new_socket("Color", in_out="OUTPUT", socket_type="NodeSocketColor")
    inp, out = group.nodes.new("NodeGroupInput"), group.nodes.new("NodeGroupOutput")
    mix = group.nodes.new("ShaderNodeMix")
    mix.data_type, mix.blend_type = "RGBA", "MULTIPLY"
    mix.inputs["Factor"].default_value = 1.0
    rgb = group.nodes.new("ShaderNodeRGB")
    rgb.outputs[0].default_value = (0.9, 0.6, 0.3, 1.0)
    group.links.new(inp.outputs[0], mix.inputs[6])  # A (colour)
    group.links.new(rgb.outputs[0], mix.inputs[7])  # B (colour)
    group.links.new(mix.outputs[2], out.inputs[0])
    return group


def _material():
    mat = node_material("Graph")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    base = nodes.new("ShaderNodeTexImage")
    base.image = _image("Base", 1)
    group = nodes.new("ShaderNodeGroup")
    group.node_tree = _tint_group()
    reroute = nodes.new("NodeReroute")
    links.new(base.outputs["Color"], group.inputs[0])
    links.new(group.outputs[0], reroute.inputs[0])
    links.new(reroute.outputs[0], bsdf.inputs["Base Color"])
    glow = nodes.new("ShaderNodeTexImage")
    glow.image = _image("Glow", 2, "Non-Color")
    invert = nodes.new("ShaderNodeInvert")
    invert.inputs["Fac"].default_value = 0.7
    gamma = nodes.new("ShaderNodeGamma")
    gamma.inputs["Gamma"].default_value = 2.2
    links.new(glow.outputs["Color"], invert.inputs["Color"])
    links.new(invert.outputs["Color"], gamma.inputs["Color"])
    links.new(gamma.outputs["Color"], bsdf.inputs["Emission Color"])
    bsdf.inputs["Emission Strength"].default_value = 0.5
    return mat


@pytest.mark.slow
def test_node_graph_matches_cycles(tmp_path):
    _compare(tmp_path, _plane_scene(_material), "node graph", 0.002, 0.01)


def test_unsupported_node_is_named_and_its_value_used(scene, tmp_path, capfd):
    mat = node_material("Noisy")
    noise = mat.node_tree.nodes.new("ShaderNodeTexNoise")
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.2, 0.4, 0.6, 1.0)
    bsdf.inputs["Specular IOR Level"].default_value = 0.0  # diffuse only: colour ratios
    mat.node_tree.links.new(noise.outputs["Color"], bsdf.inputs["Base Color"])
    add_plane(material=mat)
    add_light("SUN")
    add_camera(ortho_scale=2.0)
    scene.lucent.aa_samples = 1
    combined = render_passes(scene, tmp_path)["Combined"]
    captured = capfd.readouterr()
    assert "Noise Texture" in captured.out + captured.err
    np.testing.assert_allclose(combined[32, 32, 0] / combined[32, 32, 2], 0.2 / 0.6, rtol=0.05)


def _metallic_roughness_material():
    """What Blender's glTF importer builds for a metallic-roughness texture: Separate Color of
    a Non-Color image, G to Roughness (here through Math Multiply, a roughness factor), B to
    Metallic."""
    mat = node_material("MetalRough")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.9, 0.7, 0.4, 1.0)
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("MetalRough", 3, "Non-Color")
    separate = nodes.new("ShaderNodeSeparateColor")
    factor = nodes.new("ShaderNodeMath")
    factor.operation = "MULTIPLY"
    factor.inputs[1].default_value = 0.8
    links.new(image.outputs["Color"], separate.inputs["Color"])
    links.new(separate.outputs["Green"], factor.inputs[0])
    links.new(factor.outputs[0], bsdf.inputs["Roughness"])
    links.new(separate.outputs["Blue"], bsdf.inputs["Metallic"])
    return mat


@pytest.mark.slow
def test_per_pixel_roughness_and_metallic_match_cycles(tmp_path):
    """Roughness and Metallic vary per pixel: the shader reads Cycles' whole GGX tables."""
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})
    build = _plane_scene(_metallic_roughness_material, point)
    _compare(tmp_path, build, "metallic-roughness", 0.005, 0.02, varied=False)


def _ramp_material():
    """Base Color from a Color Ramp of a Map Range of an image's red channel; Roughness from
    a Clamp; Emission from Combine Color of Bright/Contrast channels."""
    mat = node_material("Ramp")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("RampSource", 4, "Non-Color")
    separate = nodes.new("ShaderNodeSeparateColor")
    map_range = nodes.new("ShaderNodeMapRange")
    map_range.inputs["From Min"].default_value = 0.2
    map_range.inputs["From Max"].default_value = 0.8
    ramp = nodes.new("ShaderNodeValToRGB")
    ramp.color_ramp.elements[0].color = (0.1, 0.2, 0.8, 1.0)
    ramp.color_ramp.elements[1].color = (0.9, 0.6, 0.1, 1.0)
    ramp.color_ramp.elements.new(0.4).color = (0.2, 0.8, 0.3, 1.0)
    clamp = nodes.new("ShaderNodeClamp")
    clamp.inputs["Min"].default_value = 0.3
    clamp.inputs["Max"].default_value = 0.6
    bright = nodes.new("ShaderNodeBrightContrast")
    bright.inputs["Bright"].default_value = 0.1
    bright.inputs["Contrast"].default_value = 0.4
    combine = nodes.new("ShaderNodeCombineColor")
    links.new(image.outputs["Color"], separate.inputs["Color"])
    links.new(separate.outputs["Red"], map_range.inputs["Value"])
    links.new(map_range.outputs["Result"], ramp.inputs["Fac"])
    links.new(ramp.outputs["Color"], bsdf.inputs["Base Color"])
    links.new(separate.outputs["Green"], clamp.inputs["Value"])
    links.new(clamp.outputs["Result"], bsdf.inputs["Roughness"])
    links.new(image.outputs["Color"], bright.inputs["Color"])
    separate2 = nodes.new("ShaderNodeSeparateColor")
    links.new(bright.outputs["Color"], separate2.inputs["Color"])
    links.new(separate2.outputs["Blue"], combine.inputs["Red"])
    links.new(separate2.outputs["Red"], combine.inputs["Blue"])
    links.new(combine.outputs["Color"], bsdf.inputs["Emission Color"])
    bsdf.inputs["Emission Strength"].default_value = 0.3
    return mat


@pytest.mark.slow
def test_ramp_map_range_clamp_combine_match_cycles(tmp_path):
    _compare(tmp_path, _plane_scene(_ramp_material), "ramp graph", 0.003, 0.02)


def _mapped_material():
    """An image through Mapping (Point: location, rotation, non-uniform scale) of the Texture
    Coordinate's UV: a tiled, rotated texture."""
    mat = node_material("Mapped")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Tiles", 6)
    mapping = nodes.new("ShaderNodeMapping")
    mapping.inputs["Location"].default_value = (0.1, -0.2, 0.0)
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, 0.5)
    mapping.inputs["Scale"].default_value = (2.0, 3.0, 1.0)
    coords = nodes.new("ShaderNodeTexCoord")
    links.new(coords.outputs["UV"], mapping.inputs["Vector"])
    links.new(mapping.outputs["Vector"], image.inputs["Vector"])
    links.new(image.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    return mat


@pytest.mark.slow
def test_mapping_of_uv_matches_cycles(tmp_path):
    _compare(tmp_path, _plane_scene(_mapped_material), "mapped texture", 0.003, 0.02)


def _rim_material():
    """Rim colours: Mix of two colours by Layer Weight (Facing), then Mix by a Fresnel (IOR
    1.6) towards white, and Roughness from Layer Weight (Fresnel), on a sphere."""
    mat = node_material("Rim")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    layer = nodes.new("ShaderNodeLayerWeight")
    layer.inputs["Blend"].default_value = 0.3
    fresnel = nodes.new("ShaderNodeFresnel")
    fresnel.inputs["IOR"].default_value = 1.6
    first, second = nodes.new("ShaderNodeMix"), nodes.new("ShaderNodeMix")
    for mix, a, b in (
        (first, (0.8, 0.1, 0.1, 1.0), (0.1, 0.3, 0.9, 1.0)),
        (second, None, (1, 1, 1, 1)),
    ):
        mix.data_type = "RGBA"
        if a is not None:
            mix.inputs[6].default_value = a
        mix.inputs[7].default_value = b
    links.new(layer.outputs["Facing"], first.inputs[0])
    links.new(first.outputs[2], second.inputs[6])
    links.new(fresnel.outputs["Fac"], second.inputs[0])
    links.new(second.outputs[2], bsdf.inputs["Base Color"])
    links.new(layer.outputs["Fresnel"], bsdf.inputs["Roughness"])
    return mat


def _rim_scene(engine):
    scene = empty_scene(*SIZE, engine=engine)
    add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=_rim_material())
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.0), angle=0.0)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    return scene


@pytest.mark.slow
def test_fresnel_and_layer_weight_match_cycles(tmp_path):
    _compare(tmp_path, _rim_scene, "fresnel and layer weight", 0.005, 0.03)


def _hsv_material():
    """An 8-bit sRGB image through Hue/Saturation/Value (hue turned, saturation raised past
    1 so it clamps, value lowered, factor 0.8) into Base Color."""
    mat = node_material("HSV")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Hues", 7)
    hsv = nodes.new("ShaderNodeHueSaturation")
    for name, value in (("Hue", 0.62), ("Saturation", 1.8), ("Value", 0.9), ("Fac", 0.8)):
        hsv.inputs[name].default_value = value
    links.new(image.outputs["Color"], hsv.inputs["Color"])
    links.new(hsv.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    return mat


@pytest.mark.slow
def test_hue_saturation_value_matches_cycles(tmp_path):
    _compare(tmp_path, _plane_scene(_hsv_material), "hue/saturation/value", 0.003, 0.02)


def _curves_material(extend):
    """An 8-bit image through RGB Curves: every curve's ends moved to x 0.1 and 0.6 (so the
    image's darkest and brightest texels fall outside and `extend` decides), an S on the
    combined curve, a lifted red, a lowered blue; factor 0.9."""
    mat = node_material(f"Curves {extend}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Curved", 8)
    curves = nodes.new("ShaderNodeRGBCurve")
    mapping = curves.mapping
    mapping.extend = extend
    for k, curve in enumerate(mapping.curves):
        curve.points[0].location = (0.1, 0.05 * k)
        curve.points[1].location = (0.6, 1.0 - 0.1 * k)
    mapping.curves[3].points.new(0.25, 0.15)
    mapping.curves[3].points.new(0.45, 0.85)
    mapping.curves[0].points.new(0.3, 0.6)
    mapping.curves[2].points.new(0.4, 0.2)
    mapping.update()
    curves.inputs["Fac"].default_value = 0.9
    links.new(image.outputs["Color"], curves.inputs["Color"])
    links.new(curves.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    return mat


def _channel_graph(name, seed, into_base_color=True):
    """A material whose Base Color is a Combine Color and an 8-bit image split into its
    channels: (material, nodes, links, the Separate Color, the Combine Color); with
    `into_base_color` False the Combine Color feeds nothing yet (the Base Color keeps its
    value)."""
    mat = node_material(name)
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image(f"{name} image", seed)
    split, join = nodes.new("ShaderNodeSeparateColor"), nodes.new("ShaderNodeCombineColor")
    links.new(image.outputs["Color"], split.inputs[0])
    if into_base_color:
        links.new(join.outputs[0], nodes["Principled BSDF"].inputs["Base Color"])
    return mat, nodes, links, split, join


def _float_curve_material(extend):
    """An image's red through a Float Curve (ends at x 0.1 and 0.6, a bump between; factor
    0.85) into the red of a Combine Color that keeps the image's green and blue."""
    mat, nodes, links, split, join = _channel_graph(f"Float curve {extend}", 9)
    curve = nodes.new("ShaderNodeFloatCurve")
    mapping = curve.mapping
    mapping.extend = extend
    mapping.curves[0].points[0].location = (0.1, 0.1)
    mapping.curves[0].points[1].location = (0.6, 0.7)
    mapping.curves[0].points.new(0.3, 0.9)
    mapping.update()
    curve.inputs["Factor"].default_value = 0.85
    links.new(split.outputs[0], curve.inputs["Value"])
    links.new(curve.outputs[0], join.inputs[0])
    links.new(split.outputs[1], join.inputs[1])
    links.new(split.outputs[2], join.inputs[2])
    return mat


def _vector_curves_material(extend):
    """An image's colour mapped to [-1, 1] (Vector Math Scale and Add) through Vector Curves
    (X lifted, Y an S, Z lowered; ends inside the range, so `extend` decides), factor 0.8,
    then back to [0, 1] into Base Color."""
    mat = node_material(f"Vector curves {extend}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links

    def affine(socket, scale, offset):
        scaled, shifted = nodes.new("ShaderNodeVectorMath"), nodes.new("ShaderNodeVectorMath")
        scaled.operation, shifted.operation = "SCALE", "ADD"
        scaled.inputs["Scale"].default_value = scale
        shifted.inputs[1].default_value = (offset, offset, offset)
        links.new(socket, scaled.inputs[0])
        links.new(scaled.outputs[0], shifted.inputs[0])
        return shifted.outputs[0]

    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Vector curved", 11)
    curves = nodes.new("ShaderNodeVectorCurve")
    mapping = curves.mapping
    mapping.extend = extend
    for k, curve in enumerate(mapping.curves):
        curve.points[0].location = (-0.6, -0.8 + 0.2 * k)
        curve.points[1].location = (0.7, 0.9 - 0.3 * k)
    mapping.curves[0].points.new(0.0, 0.4)
    mapping.curves[1].points.new(-0.2, -0.5)
    mapping.curves[1].points.new(0.3, 0.6)
    mapping.update()
    curves.inputs["Fac"].default_value = 0.8
    links.new(affine(image.outputs["Color"], 2.0, -1.0), curves.inputs["Vector"])
    links.new(affine(curves.outputs[0], 0.5, 0.5), nodes["Principled BSDF"].inputs["Base Color"])
    return mat


CURVE_MATERIALS = {
    "rgb curves": _curves_material,
    "float curve": _float_curve_material,
    "vector curves": _vector_curves_material,
}


@pytest.mark.slow
@pytest.mark.parametrize("extend", ["EXTRAPOLATED", "HORIZONTAL"])
@pytest.mark.parametrize("kind", sorted(CURVE_MATERIALS))
def test_curves_match_cycles(tmp_path, kind, extend):
    material = CURVE_MATERIALS[kind]
    _compare(tmp_path, _plane_scene(lambda: material(extend)), f"{kind} {extend}", 0.003, 0.02)


def _float_mix_material():
    """Float Mix nodes into Combine Color: red mixes the image's red and green by its blue
    (clamped factor), green mixes 0.2 and the red by 2 x blue - 0.5 (unclamped: it
    extrapolates), blue from the image."""
    mat, nodes, links, split, join = _channel_graph("Float mix", 10)
    first, second = nodes.new("ShaderNodeMix"), nodes.new("ShaderNodeMix")
    scale = nodes.new("ShaderNodeMath")
    scale.operation, scale.use_clamp = "MULTIPLY", False
    scale.inputs[1].default_value = 2.0
    shift = nodes.new("ShaderNodeMath")
    shift.operation = "SUBTRACT"
    shift.inputs[1].default_value = 0.5
    links.new(split.outputs[2], scale.inputs[0])
    links.new(scale.outputs[0], shift.inputs[0])
    for mix in (first, second):
        mix.data_type = "FLOAT"
    second.clamp_factor = False
    by_id = [{s.identifier: s for s in mix.inputs} for mix in (first, second)]
    links.new(split.outputs[2], by_id[0]["Factor_Float"])
    links.new(split.outputs[0], by_id[0]["A_Float"])
    links.new(split.outputs[1], by_id[0]["B_Float"])
    links.new(shift.outputs[0], by_id[1]["Factor_Float"])
    by_id[1]["A_Float"].default_value = 0.2
    links.new(split.outputs[0], by_id[1]["B_Float"])
    links.new(first.outputs[0], join.inputs[0])
    links.new(second.outputs[0], join.inputs[1])
    links.new(split.outputs[2], join.inputs[2])
    return mat


@pytest.mark.slow
def test_float_mix_matches_cycles(tmp_path):
    _compare(tmp_path, _plane_scene(_float_mix_material), "float mix", 0.003, 0.02)


def _math_material():
    """Math nodes on an image's channels into Combine Color: Square Root of the red, Sine of
    three times the green, twice the Absolute of the blue less 0.5 (Floored Modulo 1 of it)."""
    mat, nodes, links, split, join = _channel_graph("Math", 11)

    def math(operation, a, b=0.0):
        return math_node(mat.node_tree, operation, a, b)

    links.new(math("SQRT", split.outputs[0]), join.inputs[0])
    links.new(math("SINE", math("MULTIPLY", split.outputs[1], 3.0)), join.inputs[1])
    blue = math("MULTIPLY", math("ABSOLUTE", math("SUBTRACT", split.outputs[2], 0.5)), 2.0)
    links.new(math("FLOORED_MODULO", blue, 1.0), join.inputs[2])
    return mat


@pytest.mark.slow
def test_math_functions_match_cycles(tmp_path):
    _compare(tmp_path, _plane_scene(_math_material), "math functions", 0.003, 0.02)


def _roughness_group():
    """A node group computing Roughness inside: its float input times 0.7 (Math), plus 0.1."""
    group = bpy.data.node_groups.new("Rough", "ShaderNodeTree")
    group.interface.new_socket("Value", in_out="INPUT", socket_type="NodeSocketFloat")
    group.interface.new_socket("Amount", in_out="INPUT", socket_type="NodeSocketFloat")
    group.interface.new_socket("Value", in_out="OUTPUT", socket_type="NodeSocketFloat")
    inp, out = group.nodes.new("NodeGroupInput"), group.nodes.new("NodeGroupOutput")
    scale, offset = group.nodes.new("ShaderNodeMath"), group.nodes.new("ShaderNodeMath")
    scale.operation = "MULTIPLY"
    group.links.new(inp.outputs[0], scale.inputs[0])
    group.links.new(inp.outputs[1], scale.inputs[1])
    offset.inputs[1].default_value = 0.1
    group.links.new(scale.outputs[0], offset.inputs[0])
    group.links.new(offset.outputs[0], out.inputs[0])
    return group


def _grouped_roughness_material():
    """Roughness from an image's green through a node group whose Math reads the Group Input
    (one input linked, one left at the group node's own value 0.7)."""
    mat, nodes, links, split, join = _channel_graph("Grouped roughness", 12)
    group = nodes.new("ShaderNodeGroup")
    group.node_tree = _roughness_group()
    group.inputs[1].default_value = 0.7
    links.new(split.outputs[1], group.inputs[0])
    links.new(group.outputs[0], nodes["Principled BSDF"].inputs["Roughness"])
    for k in range(3):
        join.inputs[k].default_value = 0.6
    return mat


@pytest.mark.slow
def test_scalar_graph_inside_a_group_matches_cycles(tmp_path):
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})
    build = _plane_scene(_grouped_roughness_material, point)
    _compare(tmp_path, build, "grouped roughness", 0.005, 0.02, varied=False)


def _colour_into_float_material():
    """Colours linked into float sockets (Cycles takes their luminance): an image's Color into
    the red of a Combine Color and into Roughness, a Color Ramp's Color into the green."""
    mat, nodes, links, split, join = _channel_graph("Colour to float", 11)
    image = split.inputs[0].links[0].from_node
    ramp = nodes.new("ShaderNodeValToRGB")
    ramp.color_ramp.elements[0].color = (0.9, 0.1, 0.2, 1.0)
    ramp.color_ramp.elements[1].color = (0.1, 0.3, 0.9, 1.0)
    links.new(image.outputs["Color"], join.inputs[0])
    links.new(split.outputs[1], ramp.inputs["Fac"])
    links.new(ramp.outputs["Color"], join.inputs[1])
    links.new(split.outputs[2], join.inputs[2])
    links.new(image.outputs["Color"], nodes["Principled BSDF"].inputs["Roughness"])
    return mat


@pytest.mark.slow
def test_colour_into_a_float_socket_is_its_luminance_as_in_cycles(tmp_path):
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})
    build = _plane_scene(_colour_into_float_material, point)
    _compare(tmp_path, build, "colour into float", 0.005, 0.02)


def _emission_shader_material():
    """An Emission shader (no BSDF) whose Color is an image through Invert."""
    mat = node_material("Glow shader")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.remove(nodes["Principled BSDF"])
    emission = nodes.new("ShaderNodeEmission")
    emission.inputs["Strength"].default_value = 1.7
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Glow shader image", 12)
    invert = nodes.new("ShaderNodeInvert")
    invert.inputs["Fac"].default_value = 0.4
    links.new(image.outputs["Color"], invert.inputs["Color"])
    links.new(invert.outputs["Color"], emission.inputs["Color"])
    links.new(emission.outputs[0], nodes["Material Output"].inputs["Surface"])
    return mat


@pytest.mark.slow
def test_emission_shader_matches_cycles(tmp_path):
    _compare(tmp_path, _plane_scene(_emission_shader_material), "emission shader", 0.002, 0.01)


def _principled_inputs_material(with_transmission):
    """Coat Weight, Coat Tint and Emission Strength (and Transmission Weight) from an image's
    channels, per pixel."""
    mat, nodes, links, split, join = _channel_graph(
        f"Inputs {with_transmission}", 13, into_base_color=False
    )
    bsdf = nodes["Principled BSDF"]
    links.new(split.outputs[0], bsdf.inputs["Coat Weight"])
    links.new(join.outputs[0], bsdf.inputs["Coat Tint"])
    links.new(split.outputs[2], join.inputs[0])
    links.new(split.outputs[1], join.inputs[1])
    join.inputs[2].default_value = 0.7
    bsdf.inputs["Emission Color"].default_value = (0.9, 0.5, 0.2, 1.0)
    links.new(split.outputs[1], bsdf.inputs["Emission Strength"])
    bsdf.inputs["Base Color"].default_value = (0.6, 0.4, 0.3, 1.0)
    bsdf.inputs["Coat Roughness"].default_value = 0.3
    if with_transmission:
        links.new(split.outputs[2], bsdf.inputs["Transmission Weight"])
    return mat


@pytest.mark.slow
def test_other_principled_inputs_per_pixel_match_cycles(tmp_path):
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})
    build = _plane_scene(lambda: _principled_inputs_material(False), point)
    _compare(tmp_path, build, "coat and emission inputs", 0.005, 0.03)


def _ior_inputs_material():
    """IOR, Specular IOR Level, Specular Tint, Coat Roughness and Coat IOR from an image's
    channels (through Map Range where the socket's range is not [0, 1]), per pixel."""
    mat, nodes, links, split, join = _channel_graph("IOR inputs", 19, into_base_color=False)
    bsdf = nodes["Principled BSDF"]

    def ranged(output, low, high):
        node = nodes.new("ShaderNodeMapRange")
        node.inputs["To Min"].default_value, node.inputs["To Max"].default_value = low, high
        links.new(output, node.inputs["Value"])
        return node.outputs["Result"]

    links.new(ranged(split.outputs[0], 1.1, 2.5), bsdf.inputs["IOR"])
    links.new(split.outputs[1], bsdf.inputs["Specular IOR Level"])
    links.new(join.outputs[0], bsdf.inputs["Specular Tint"])
    links.new(split.outputs[2], join.inputs[0])
    links.new(split.outputs[0], join.inputs[1])
    join.inputs[2].default_value = 0.8
    links.new(split.outputs[2], bsdf.inputs["Coat Roughness"])
    links.new(ranged(split.outputs[1], 1.2, 2.2), bsdf.inputs["Coat IOR"])
    bsdf.inputs["Base Color"].default_value = (0.2, 0.3, 0.5, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.3
    bsdf.inputs["Metallic"].default_value = 0.3
    bsdf.inputs["Coat Weight"].default_value = 0.6
    return mat


@pytest.mark.slow
def test_ior_and_coat_inputs_per_pixel_match_cycles(tmp_path):
    """Read as their unlinked values (before this was built) this measured 16.2 % mean."""
    point = ("POINT", {"energy": 60.0, "location": (0.5, -0.8, 1.1), "shadow_soft_size": 0.0})
    build = _plane_scene(_ior_inputs_material, point)
    _compare(tmp_path, build, "IOR and coat inputs", 0.005, 0.03, cycles_samples=16)


def _sheen_and_anisotropy_material():
    """Sheen Weight, Anisotropic, Anisotropic Rotation and Diffuse Roughness (Blender 4.3+)
    from an image's channels and a Sheen Tint from them, per pixel, on a half metal: the
    anisotropic lobes turn about Cycles' default tangent (radial about the object's Z, from
    the Generated coordinate), which on a plane is a circle about its centre."""
    mat, nodes, links, split, join = _channel_graph(
        "Sheen and anisotropy", 17, into_base_color=False
    )
    bsdf = nodes["Principled BSDF"]
    links.new(split.outputs[0], bsdf.inputs["Sheen Weight"])
    links.new(split.outputs[1], bsdf.inputs["Anisotropic"])
    links.new(split.outputs[2], bsdf.inputs["Anisotropic Rotation"])
    links.new(join.outputs[0], bsdf.inputs["Sheen Tint"])
    links.new(split.outputs[2], join.inputs[0])
    links.new(split.outputs[0], join.inputs[1])
    join.inputs[2].default_value = 0.5
    if "Diffuse Roughness" in bsdf.inputs:
        links.new(split.outputs[1], bsdf.inputs["Diffuse Roughness"])
    bsdf.inputs["Base Color"].default_value = (0.7, 0.5, 0.3, 1.0)
    bsdf.inputs["Metallic"].default_value = 0.5
    bsdf.inputs["Roughness"].default_value = 0.35
    bsdf.inputs["Sheen Roughness"].default_value = 0.4
    return mat


@pytest.mark.slow
def test_sheen_and_anisotropy_inputs_per_pixel_match_cycles(tmp_path):
    """Without the sheen and the anisotropy (their unlinked values) this measured 6.9 % mean."""
    point = ("POINT", {"energy": 60.0, "location": (0.6, -0.9, 1.0), "shadow_soft_size": 0.0})
    build = _plane_scene(_sheen_and_anisotropy_material, point)
    _compare(tmp_path, build, "sheen and anisotropy inputs", 0.01, 0.05, cycles_samples=16)


def _rough_diffuse_material():
    mat = node_material("Rough diffuse")
    nodes = mat.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (0.8, 0.6, 0.3, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.9
    mat.node_tree.links.new(diffuse.outputs[0], nodes["Material Output"].inputs["Surface"])
    return mat


@pytest.mark.slow
@pytest.mark.skipif(bpy.app.version < (4, 3, 0), reason="Cycles' Oren-Nayar changed in 4.3")
def test_diffuse_bsdf_roughness_matches_cycles(tmp_path):
    """A Diffuse BSDF's Roughness is Cycles' Oren-Nayar (as Lambert: 13.3 % mean here)."""
    point = ("POINT", {"energy": 40.0, "location": (0.9, -0.9, 0.6), "shadow_soft_size": 0.0})
    build = _plane_scene(_rough_diffuse_material, point)
    _compare(tmp_path, build, "rough diffuse", 0.005, 0.02, varied=False)


@pytest.mark.slow
def test_transmission_weight_per_pixel_matches_cycles(tmp_path):
    """A Transmission Weight from an image: the glass closure's reflection is the dielectric's
    lobe (without it 2.2 % mean, p99 15 %); Cycles samples the glass, so 64 spp."""
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})
    build = _plane_scene(lambda: _principled_inputs_material(True), point)
    _compare(tmp_path, build, "transmission input", 0.008, 0.04, cycles_samples=64)


def _vector_material():
    """Vector nodes on a sphere: an image looked up at the Texture Coordinate's Object
    position (Vector Math Scale and Add), Emission Color from the absolute object Normal
    (Vector Math Absolute), Roughness from Separate XYZ of the position (through Math) and
    from a Dot Product, a vector into a float socket (Coat Weight: the average)."""
    mat = node_material("Vectors")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    coords = nodes.new("ShaderNodeTexCoord")
    scale, add, absolute = (nodes.new("ShaderNodeVectorMath") for _ in range(3))
    scale.operation, add.operation, absolute.operation = "SCALE", "ADD", "ABSOLUTE"
    scale.inputs["Scale"].default_value = 0.6
    add.inputs[1].default_value = (0.5, 0.5, 0.0)
    links.new(coords.outputs["Object"], scale.inputs[0])
    links.new(scale.outputs[0], add.inputs[0])
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Object lookup", 14)
    links.new(add.outputs[0], image.inputs["Vector"])
    links.new(image.outputs["Color"], bsdf.inputs["Base Color"])
    links.new(coords.outputs["Normal"], absolute.inputs[0])
    links.new(absolute.outputs[0], bsdf.inputs["Emission Color"])
    bsdf.inputs["Emission Strength"].default_value = 0.3
    split, math, dot = (
        nodes.new("ShaderNodeSeparateXYZ"),
        nodes.new("ShaderNodeMath"),
        nodes.new("ShaderNodeVectorMath"),
    )
    dot.operation = "DOT_PRODUCT"
    dot.inputs[1].default_value = (0.2, 0.1, 0.3)
    math.operation = "ADD"
    links.new(coords.outputs["Object"], split.inputs[0])
    links.new(coords.outputs["Object"], dot.inputs[0])
    links.new(split.outputs["X"], math.inputs[0])
    links.new(dot.outputs["Value"], math.inputs[1])
    clamp = nodes.new("ShaderNodeClamp")
    clamp.inputs["Min"].default_value = 0.1
    links.new(math.outputs[0], clamp.inputs["Value"])
    links.new(clamp.outputs[0], bsdf.inputs["Roughness"])
    links.new(absolute.outputs[0], bsdf.inputs["Coat Weight"])
    return mat


def _vector_scene(engine):
    scene = empty_scene(*SIZE, engine=engine)
    sphere = add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=_vector_material())
    sphere.rotation_euler = (0.3, 0.0, 0.5)  # object space differs from world space
    return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)


def _point_light_from_above(scene, location, energy):
    add_light("POINT", energy=energy, location=location, shadow_soft_size=0.0)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    return scene


@pytest.mark.slow
def test_vector_nodes_match_cycles(tmp_path):
    _compare(tmp_path, _vector_scene, "vector nodes", 0.005, 0.03)


def _vertex_color_scene(engine):
    """A 6 x 6 grid with random byte colours per point: Base Color from the Color Attribute,
    Roughness from an Attribute node's Fac of it (the RGB average)."""
    import bmesh

    scene = empty_scene(*SIZE, engine=engine)
    mat = node_material("Painted")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    colors, attribute = nodes.new("ShaderNodeVertexColor"), nodes.new("ShaderNodeAttribute")
    attribute.attribute_name = "Paint"
    links.new(colors.outputs["Color"], bsdf.inputs["Base Color"])
    links.new(attribute.outputs["Fac"], bsdf.inputs["Roughness"])
    mesh = bpy.data.meshes.new("Painted")
    bm = bmesh.new()
    bmesh.ops.create_grid(bm, x_segments=6, y_segments=6, size=1.0)
    bm.to_mesh(mesh)
    bm.free()
    paint = mesh.color_attributes.new("Paint", "BYTE_COLOR", "POINT")
    rng = np.random.default_rng(17)
    values = rng.uniform(0.05, 0.95, (len(mesh.vertices), 4))
    values[:, 3] = 1.0
    paint.data.foreach_set("color", values.astype(np.float32).ravel())
    mesh.materials.append(mat)
    scene.collection.objects.link(bpy.data.objects.new("Painted", mesh))
    return _point_light_from_above(scene, (0.3, -0.5, 1.2), 40.0)


@pytest.mark.slow
def test_color_attribute_matches_cycles(tmp_path):
    _compare(tmp_path, _vertex_color_scene, "color attribute", 0.005, 0.03)


def _wave_height(nodes, links):
    """A smooth wave of the object position (Sine of Separate XYZ's X times 6, plus Y): the
    output socket."""
    coords, split = nodes.new("ShaderNodeTexCoord"), nodes.new("ShaderNodeSeparateXYZ")
    scale, sine, add = (nodes.new("ShaderNodeMath") for _ in range(3))
    scale.operation, sine.operation, add.operation = "MULTIPLY", "SINE", "ADD"
    scale.inputs[1].default_value = 6.0
    links.new(coords.outputs["Object"], split.inputs[0])
    links.new(split.outputs["X"], scale.inputs[0])
    links.new(scale.outputs[0], sine.inputs[0])
    links.new(sine.outputs[0], add.inputs[0])
    links.new(split.outputs["Y"], add.inputs[1])
    return add.outputs[0]


def _bump_material(invert=False):
    """A Bump node whose Height is _wave_height, Strength 0.8, Distance 0.15."""
    mat = node_material(f"Bumpy {invert}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    height = _wave_height(nodes, links)
    bump = nodes.new("ShaderNodeBump")
    bump.inputs["Strength"].default_value = 0.8
    bump.inputs["Distance"].default_value = 0.15
    bump.invert = invert
    links.new(height, bump.inputs["Height"])
    links.new(bump.outputs[0], nodes["Principled BSDF"].inputs["Normal"])
    return mat


@pytest.mark.slow
@pytest.mark.parametrize("invert", [False, True])
def test_bump_matches_cycles(tmp_path, invert):
    """Where the Bump node has a Filter Width (Blender 4.4+) Lucent steps as Cycles does;
    Blender 4.2's Cycles steps a whole ray differential of its own (a disc in the tangent
    plane, not the pixel's footprint), which Lucent approximates by the pixel's: 1.3 %."""
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})
    build = _plane_scene(lambda: _bump_material(invert), point)
    mean, p99 = (0.003, 0.01) if _bump_has_filter_width() else (0.02, 0.06)
    _compare(tmp_path, build, f"bump (invert {invert})", mean, p99)


def _displacement_material(method="BUMP"):
    """_wave_height into a Displacement node (Midlevel 0.3, Scale 0.12) on the Material
    Output's Displacement, the material's Displacement method `method`."""
    mat = node_material(f"Displaced {method}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    displacement = nodes.new("ShaderNodeDisplacement")
    displacement.inputs["Midlevel"].default_value = 0.3
    displacement.inputs["Scale"].default_value = 0.12
    links.new(_wave_height(nodes, links), displacement.inputs["Height"])
    links.new(displacement.outputs[0], nodes["Material Output"].inputs["Displacement"])
    mat.displacement_method = method
    return mat


@pytest.mark.slow
@pytest.mark.parametrize("scale, space", [(1.0, "OBJECT"), (2.0, "OBJECT"), (2.0, "WORLD")])
def test_displacement_as_bump_matches_cycles(tmp_path, scale, space):
    """A Displacement node on the Material Output with Bump Only (Blender's default): Cycles
    bumps the shading normal with the offset (Height - Midlevel) x Scale, and so does Lucent
    (a Bump of Strength 1, Distance 1, Filter Width 0.1; in object space, the node's default,
    the distance times the object's scale). Measured mean 0.42 / 0.44 / 0.13 % (scale 1,
    scale 2 in object and in world space; the object's scale ignored: 14 %; Filter Width 1:
    3.4 %); before, the output was ignored: 25.9 %, p99 82 %."""
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})

    def material():
        mat = _displacement_material()
        mat.node_tree.nodes["Displacement"].space = space
        return mat

    def build(engine):
        scene = empty_scene(*SIZE, engine=engine)
        plane = add_plane(size=2.0 / scale, material=material())
        plane.scale = (scale, scale, scale)
        add_light(point[0], **point[1])
        add_camera(location=(0, 0, 5), ortho_scale=2.0)
        return scene

    mean, p99 = (0.007, 0.025) if _bump_has_filter_width() else (0.03, 0.08)
    _compare(tmp_path, build, f"displacement as bump ({space}, scale {scale})", mean, p99)


def test_true_displacement_is_parallax_mapped():
    """Displacement Only moves Cycles' geometry: Lucent marks the relief's range for parallax
    occlusion mapping ((0 - Midlevel) x Scale to (1 - Midlevel) x Scale) over the same bump;
    with a linked Scale (its range unknown) it bumps only and says so. Bump Only: no range."""
    from lucent.snapshot.materials import extract_material

    warnings = []
    data = extract_material(_displacement_material("DISPLACEMENT"), {}, warnings)
    assert data.bump_graph is not None and data.bump[:2] == (1.0, 1.0)
    np.testing.assert_allclose(data.parallax, (-0.3 * 0.12, 0.7 * 0.12))
    assert warnings == []
    mat = _displacement_material("DISPLACEMENT")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    links.new(_wave_height(nodes, links), nodes["Displacement"].inputs["Scale"])
    linked = extract_material(mat, {}, warnings)
    assert linked.parallax == () and any("bumps the normal" in w for w in warnings), warnings
    warnings.clear()
    bumped = extract_material(_displacement_material("BUMP"), {}, warnings)
    assert bumped.bump_graph is not None and bumped.parallax == () and warnings == []


def _two_uv_maps_scene(engine):
    """A plane with a second UV map ("Turned": the first rotated and scaled): Base Color from
    an image on the second (a UV Map node naming it), Roughness from another on the first
    (an Image Texture with no vector: the render UV map)."""
    scene = empty_scene(*SIZE, engine=engine)
    mat = node_material("Two UV maps")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    turned = nodes.new("ShaderNodeUVMap")
    turned.uv_map = "Turned"
    base = nodes.new("ShaderNodeTexImage")
    base.image = _image("On the second map", 29)
    links.new(turned.outputs["UV"], base.inputs["Vector"])
    links.new(base.outputs["Color"], bsdf.inputs["Base Color"])
    rough = nodes.new("ShaderNodeTexImage")
    rough.image = _image("On the first map", 31, "Non-Color")
    links.new(rough.outputs["Color"], bsdf.inputs["Roughness"])
    plane = add_plane(size=2.0, material=mat)
    layers = plane.data.uv_layers
    first_name = layers.active.name
    layers.new(name="Turned")
    # Layer references go stale when a layer is added: look both up again by name.
    first = layers[first_name]
    coords = np.empty(len(first.data) * 2, np.float32)
    first.data.foreach_get("uv", coords)
    u, v = coords[0::2] - 0.5, coords[1::2] - 0.5
    coords[0::2], coords[1::2] = 0.5 + 1.7 * (0.8 * u - 0.6 * v), 0.5 + 1.3 * (0.6 * u + 0.8 * v)
    layers["Turned"].data.foreach_set("uv", coords)
    layers.active = layers[first_name]
    layers[first_name].active_render = True
    return _point_light_from_above(scene, (0.4, -0.6, 1.3), 40.0)


@pytest.mark.slow
def test_a_second_uv_map_matches_cycles(tmp_path):
    """(Before this, the Base Color image made its map the mesh's only one: 7.0 % mean.)"""
    _compare(tmp_path, _two_uv_maps_scene, "two UV maps", 0.003, 0.02)


def _mixed_shaders_material(add):
    """A Mix Shader (Fac: a Layer Weight's Facing) of a
    red Diffuse BSDF and a Principled metal with an image Base Color, or an Add Shader of a
    Diffuse BSDF and a coated Principled BSDF."""
    mat = node_material(f"Mixed shaders {add}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    principled = nodes["Principled BSDF"]
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (0.7, 0.15, 0.1, 1.0)
    if add:
        diffuse.inputs["Color"].default_value = (0.2, 0.3, 0.05, 1.0)
        principled.inputs["Base Color"].default_value = (0.1, 0.2, 0.5, 1.0)
        principled.inputs["Coat Weight"].default_value = 0.8
        principled.inputs["Roughness"].default_value = 0.4
        mix = nodes.new("ShaderNodeAddShader")
        links.new(diffuse.outputs[0], mix.inputs[0])
        links.new(principled.outputs[0], mix.inputs[1])
    else:
        image = nodes.new("ShaderNodeTexImage")
        image.image = _image("Mixed metal", 37)
        links.new(image.outputs["Color"], principled.inputs["Base Color"])
        principled.inputs["Metallic"].default_value = 1.0
        principled.inputs["Roughness"].default_value = 0.3
        weight = nodes.new("ShaderNodeLayerWeight")
        weight.inputs["Blend"].default_value = 0.4
        mix = nodes.new("ShaderNodeMixShader")
        links.new(weight.outputs["Facing"], mix.inputs["Fac"])
        links.new(diffuse.outputs[0], mix.inputs[1])
        links.new(principled.outputs[0], mix.inputs[2])
    links.new(mix.outputs[0], nodes["Material Output"].inputs["Surface"])
    return mat


def _mixed_scene(add):
    def build(engine):
        scene = empty_scene(*SIZE, engine=engine)
        add_sphere(
            radius=0.9, segments=64, rings=32, smooth=True, material=_mixed_shaders_material(add)
        )
        return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)

    return build


@pytest.mark.slow
@pytest.mark.parametrize("add", [False, True])
def test_mixed_and_added_shaders_match_cycles(tmp_path, add):
    """Two BSDFs in a Mix Shader (a Layer Weight factor) or an Add Shader: both closure
    stacks, weighed as Cycles weighs them (before: the first shader alone, 23 % / 80 %)."""
    _compare(tmp_path, _mixed_scene(add), f"{'added' if add else 'mixed'} shaders", 0.005, 0.03)


def _diffuse_glossy_material(distribution):
    """The classic: a Mix Shader of a Diffuse BSDF and a Glossy BSDF by a Fresnel factor (or,
    with GGX, a Glossy BSDF whose Color is an image, alone)."""
    mat = node_material(f"Diffuse and glossy {distribution}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.remove(nodes["Principled BSDF"])
    glossy = nodes.new("ShaderNodeBsdfGlossy")
    glossy.distribution = distribution
    glossy.inputs["Roughness"].default_value = 0.35
    glossy.inputs["Color"].default_value = (0.9, 0.8, 0.6, 1.0)
    output = nodes["Material Output"].inputs["Surface"]
    if distribution == "GGX":
        image = nodes.new("ShaderNodeTexImage")
        image.image = _image("Glossy colour", 41)
        links.new(image.outputs["Color"], glossy.inputs["Color"])
        links.new(glossy.outputs[0], output)
        return mat
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (0.1, 0.35, 0.6, 1.0)
    fresnel = nodes.new("ShaderNodeFresnel")
    fresnel.inputs["IOR"].default_value = 1.6
    mix = nodes.new("ShaderNodeMixShader")
    links.new(fresnel.outputs[0], mix.inputs["Fac"])
    links.new(diffuse.outputs[0], mix.inputs[1])
    links.new(glossy.outputs[0], mix.inputs[2])
    links.new(mix.outputs[0], output)
    return mat


@pytest.mark.slow
@pytest.mark.parametrize("distribution", ["MULTI_GGX", "GGX"])
def test_diffuse_and_glossy_bsdfs_match_cycles(tmp_path, distribution):
    """Glossy BSDF: one GGX lobe whose constant Fresnel is its Color (Multiscatter GGX with
    Cycles' energy compensation); mixed with a Diffuse BSDF by a Fresnel node. Before this
    (the first shader alone; a Glossy BSDF drawn as the viewport colour, diffuse): 10 % and
    978 %."""

    def build(engine):
        scene = empty_scene(*SIZE, engine=engine)
        material = _diffuse_glossy_material(distribution)
        add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=material)
        return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)

    _compare(tmp_path, build, f"diffuse and glossy ({distribution})", 0.005, 0.03)


def _view_coordinates_scene(engine):
    """Texture Coordinate Camera, Window and Reflection: an image at the Window coordinate
    into Base Color, Emission from the absolute Reflection vector, Roughness from the
    Camera-space depth, on a sphere seen in perspective."""
    scene = empty_scene(*SIZE, engine=engine)
    mat = node_material("View coordinates")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    coords = nodes.new("ShaderNodeTexCoord")
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("At the window", 43)
    links.new(coords.outputs["Window"], image.inputs["Vector"])
    links.new(image.outputs["Color"], bsdf.inputs["Base Color"])
    absolute = nodes.new("ShaderNodeVectorMath")
    absolute.operation = "ABSOLUTE"
    links.new(coords.outputs["Reflection"], absolute.inputs[0])
    links.new(absolute.outputs[0], bsdf.inputs["Emission Color"])
    bsdf.inputs["Emission Strength"].default_value = 0.3
    split, depth = nodes.new("ShaderNodeSeparateXYZ"), nodes.new("ShaderNodeMapRange")
    depth.inputs["From Min"].default_value, depth.inputs["From Max"].default_value = 3.5, 5.0
    links.new(coords.outputs["Camera"], split.inputs[0])
    links.new(split.outputs["Z"], depth.inputs["Value"])
    links.new(depth.outputs["Result"], bsdf.inputs["Roughness"])
    add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=mat)
    add_light("POINT", energy=60.0, location=(0.8, -1.0, 2.0), shadow_soft_size=0.0)
    camera = add_camera(location=(0.3, -0.4, 4.5), ortho_scale=2.0)
    camera.data.type = "PERSP"
    camera.data.lens = 60.0
    return scene


@pytest.mark.slow
def test_camera_window_and_reflection_coordinates_match_cycles(tmp_path):
    """(Before, each was read as its unlinked value with a warning: 78 % mean.)"""
    _compare(tmp_path, _view_coordinates_scene, "camera, window, reflection", 0.005, 0.03)


def _general_mapping_scene(engine):
    """Mapping nodes Lucent could not fold into the UV: a Texture-type Mapping of the Object
    coordinate whose Location is linked (an image's colour) into an Image Texture, and a
    Normal-type Mapping of the Normal coordinate, rotated and scaled, into Emission."""
    scene = empty_scene(*SIZE, engine=engine)
    mat = node_material("General mapping")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    coords = nodes.new("ShaderNodeTexCoord")
    offset = nodes.new("ShaderNodeTexImage")
    offset.image = _image("Offsets", 45, "Non-Color")
    textured = nodes.new("ShaderNodeMapping")
    textured.vector_type = "TEXTURE"
    textured.inputs["Rotation"].default_value = (0.2, -0.3, 0.9)
    textured.inputs["Scale"].default_value = (1.5, 0.7, 1.0)
    links.new(coords.outputs["Object"], textured.inputs["Vector"])
    links.new(offset.outputs["Color"], textured.inputs["Location"])
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Mapped", 47)
    links.new(textured.outputs["Vector"], image.inputs["Vector"])
    links.new(image.outputs["Color"], bsdf.inputs["Base Color"])
    turned = nodes.new("ShaderNodeMapping")
    turned.vector_type = "NORMAL"
    turned.inputs["Rotation"].default_value = (0.5, 0.1, -0.4)
    turned.inputs["Scale"].default_value = (1.0, 2.0, 0.5)
    absolute = nodes.new("ShaderNodeVectorMath")
    absolute.operation = "ABSOLUTE"
    links.new(coords.outputs["Normal"], turned.inputs["Vector"])
    links.new(turned.outputs["Vector"], absolute.inputs[0])
    links.new(absolute.outputs[0], bsdf.inputs["Emission Color"])
    bsdf.inputs["Emission Strength"].default_value = 0.3
    add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=mat)
    return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)


@pytest.mark.slow
def test_general_mapping_matches_cycles(tmp_path):
    """(Before, such a Mapping was not evaluated: 70 % mean.)"""
    _compare(tmp_path, _general_mapping_scene, "general mapping", 0.005, 0.03)


def _projected_scene(engine):
    """An image projected by the Image Texture's Sphere projection from the Generated
    coordinate into Base Color, another by its Tube projection from the Object coordinate
    into Emission, on a rotated sphere."""
    scene = empty_scene(*SIZE, engine=engine)
    mat = node_material("Projected")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    coords = nodes.new("ShaderNodeTexCoord")
    sphere, tube = nodes.new("ShaderNodeTexImage"), nodes.new("ShaderNodeTexImage")
    sphere.image, tube.image = _image("Sphere projected", 49), _image("Tube projected", 51)
    sphere.projection, tube.projection = "SPHERE", "TUBE"
    links.new(coords.outputs["Generated"], sphere.inputs["Vector"])
    links.new(coords.outputs["Object"], tube.inputs["Vector"])
    links.new(sphere.outputs["Color"], bsdf.inputs["Base Color"])
    links.new(tube.outputs["Color"], bsdf.inputs["Emission Color"])
    bsdf.inputs["Emission Strength"].default_value = 0.3
    ball = add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=mat)
    ball.rotation_euler = (0.4, 0.2, 0.6)
    return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)


@pytest.mark.slow
def test_sphere_and_tube_projections_match_cycles(tmp_path):
    """(Flat, as before: 48 % mean.)"""
    _compare(tmp_path, _projected_scene, "sphere and tube projections", 0.005, 0.05)


def _box_scene(engine):
    """An image by the Image Texture's Box projection (Blend 0.3) of the Object coordinate
    into Base Color, on a rotated sphere (every zone of the blend shows)."""
    scene = empty_scene(*SIZE, engine=engine)
    mat = node_material("Boxed")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Box projected", 55)
    image.projection, image.projection_blend = "BOX", 0.3
    links.new(nodes.new("ShaderNodeTexCoord").outputs["Object"], image.inputs["Vector"])
    links.new(image.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    ball = add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=mat)
    ball.rotation_euler = (0.4, 0.2, 0.6)
    return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)


@pytest.mark.slow
def test_box_projection_matches_cycles(tmp_path):
    """(Flat, as before: 59 % mean.)"""
    _compare(tmp_path, _box_scene, "box projection", 0.005, 0.05)


def _tangent_scene(direction):
    """An anisotropic metal whose Tangent is a Tangent node: radial about the X axis, or a UV
    map's tangent, on a rotated sphere under a point light."""

    def build(engine):
        scene = empty_scene(*SIZE, engine=engine)
        mat = node_material(f"Tangent {direction}")
        nodes, links = mat.node_tree.nodes, mat.node_tree.links
        bsdf = nodes["Principled BSDF"]
        bsdf.inputs["Base Color"].default_value = (0.9, 0.8, 0.7, 1.0)
        bsdf.inputs["Metallic"].default_value = 1.0
        bsdf.inputs["Roughness"].default_value = 0.35
        bsdf.inputs["Anisotropic"].default_value = 0.9
        tangent = nodes.new("ShaderNodeTangent")
        if direction == "UV_MAP":
            tangent.direction_type = "UV_MAP"
        else:
            tangent.direction_type, tangent.axis = "RADIAL", "X"
        links.new(tangent.outputs[0], bsdf.inputs["Tangent"])
        ball = add_sphere(radius=0.9, segments=64, rings=32, smooth=True, material=mat)
        ball.rotation_euler = (0.4, 0.2, 0.6)
        return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)

    return build


@pytest.mark.slow
@pytest.mark.parametrize("direction", ["RADIAL_X", "UV_MAP"])
def test_tangent_node_matches_cycles(tmp_path, direction):
    """(Before, Cycles' default tangent, radial about Z, for both: 84 % and 1.4 %.)"""
    _compare(tmp_path, _tangent_scene(direction), f"tangent {direction}", 0.005, 0.05)


def _bump_after_normal_map_material():
    """The Bump above with a tangent-space Normal Map (a random 8-bit image) on its Normal."""
    mat = _bump_material()
    mat.name = "Bump after normal map"
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Normals for bump", 23, "Non-Color")
    normal_map = nodes.new("ShaderNodeNormalMap")
    normal_map.inputs["Strength"].default_value = 0.5
    links.new(image.outputs["Color"], normal_map.inputs["Color"])
    links.new(normal_map.outputs["Normal"], nodes["Bump"].inputs["Normal"])
    return mat


@pytest.mark.slow
def test_bump_after_a_normal_map_matches_cycles(tmp_path):
    """A Normal Map into the Bump's Normal: the bump perturbs the mapped normal, as Cycles
    (read before this as the mesh normal, unbumped: 47 % mean)."""
    point = ("POINT", {"energy": 40.0, "location": (0.3, -0.5, 1.2), "shadow_soft_size": 0.0})
    build = _plane_scene(_bump_after_normal_map_material, point)
    mean, p99 = (0.003, 0.015) if _bump_has_filter_width() else (0.02, 0.06)
    _compare(tmp_path, build, "bump after a normal map", mean, p99)


def _bump_has_filter_width() -> bool:
    group = bpy.data.node_groups.new("Bump probe", "ShaderNodeTree")
    try:
        return group.nodes.new("ShaderNodeBump").inputs.get("Filter Width") is not None
    finally:
        bpy.data.node_groups.remove(group)


def _sampled_material(interpolation, extension):
    """A 4 x 4 8-bit image tiled past [0, 1] by a Mapping of the UV, with an interpolation and
    an extension mode."""
    mat = node_material(f"Sampled {interpolation} {extension}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image(f"Sampled {interpolation} {extension}", 15)
    image.interpolation, image.extension = interpolation, extension
    mapping = nodes.new("ShaderNodeMapping")
    mapping.inputs["Location"].default_value = (-0.6, -0.35, 0.0)
    mapping.inputs["Scale"].default_value = (2.2, 1.7, 1.0)
    links.new(nodes.new("ShaderNodeTexCoord").outputs["UV"], mapping.inputs["Vector"])
    links.new(mapping.outputs["Vector"], image.inputs["Vector"])
    links.new(image.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    return mat


@pytest.mark.slow
@pytest.mark.parametrize("extension", ["REPEAT", "EXTEND", "CLIP", "MIRROR"])
@pytest.mark.parametrize("interpolation", ["Linear", "Closest", "Cubic"])
def test_image_interpolation_and_extension_match_cycles(tmp_path, interpolation, extension):
    build = _plane_scene(lambda: _sampled_material(interpolation, extension))
    varied = interpolation != "Cubic"  # the B-spline smooths the 4 x 4 image below 0.05 std
    _compare(tmp_path, build, f"image {interpolation} {extension}", 0.003, 0.05, varied)


def _generated_scene(engine):
    """An image at the Texture Coordinate's Generated (the mesh's texture space) on a rotated,
    non-uniformly scaled sphere, and Roughness from its Z."""
    scene = empty_scene(*SIZE, engine=engine)
    mat = node_material("Generated")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    coords, split = nodes.new("ShaderNodeTexCoord"), nodes.new("ShaderNodeSeparateXYZ")
    image = nodes.new("ShaderNodeTexImage")
    image.image = _image("Generated lookup", 18)
    links.new(coords.outputs["Generated"], image.inputs["Vector"])
    links.new(image.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    links.new(coords.outputs["Generated"], split.inputs[0])
    links.new(split.outputs["Z"], nodes["Principled BSDF"].inputs["Roughness"])
    sphere = add_sphere(radius=0.8, segments=64, rings=32, smooth=True, material=mat)
    sphere.rotation_euler, sphere.scale = (0.4, 0.2, 0.7), (1.1, 0.9, 1.0)
    return _point_light_from_above(scene, (0.8, -1.0, 2.0), 60.0)


@pytest.mark.slow
def test_generated_coordinates_match_cycles(tmp_path):
    _compare(tmp_path, _generated_scene, "generated coordinates", 0.005, 0.03)
