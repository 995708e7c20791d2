"""Shader AOVs (issue 13; lucent/core/aovs.py) against Cycles' own: the view layer's colour
and value AOVs written by the materials' AOV Output nodes, 0 where a surface has none and
where nothing is hit; more AOVs than a fragment stage can write are left out with a warning."""

import math

import numpy as np

from devkit.builders import (
    add_camera,
    add_cube,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    empty_scene,
)
from devkit.comparison_scene import setup_cycles
from devkit.render_io import render_passes


def _aov_material(name, scale):
    """A diffuse material writing its Generated coordinate (times `scale`) to "tint" and its
    object-space height to "height"."""
    material = diffuse_material(name)
    tree = material.node_tree
    coordinates = tree.nodes.new("ShaderNodeTexCoord")
    tint = tree.nodes.new("ShaderNodeOutputAOV")
    tint.aov_name = "tint"
    scaled = tree.nodes.new("ShaderNodeVectorMath")
    scaled.operation = "SCALE"
    scaled.inputs["Scale"].default_value = scale
    tree.links.new(coordinates.outputs["Generated"], scaled.inputs[0])
    tree.links.new(scaled.outputs["Vector"], tint.inputs["Color"])
    height = tree.nodes.new("ShaderNodeOutputAOV")
    height.aov_name = "height"
    separate = tree.nodes.new("ShaderNodeSeparateXYZ")
    tree.links.new(coordinates.outputs["Object"], separate.inputs[0])
    tree.links.new(separate.outputs["Z"], height.inputs["Value"])
    return material


def _scene(engine, aovs=(("tint", "COLOR"), ("height", "VALUE"))):
    scene = empty_scene(96, 64, engine=engine)
    add_plane(size=8.0, material=diffuse_material("Floor"))  # no AOV nodes: 0
    add_sphere(location=(-0.9, 0.5, 1.0), material=_aov_material("A", 1.0), smooth=True)
    add_cube(
        size=1.2, location=(1.2, -0.2, 0.6), rotation=(0, 0, 0.5), material=_aov_material("B", 0.5)
    )
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3))
    add_camera(location=(0.0, -7.0, 3.5), rotation=(math.radians(68), 0.0, 0.0), lens=35.0)
    layer = scene.view_layers[0]
    for name, kind in aovs:
        aov = layer.aovs.add()
        aov.name, aov.type = name, kind
    scene.lucent.aa_samples = 1  # the first sample writes the AOVs: at the pixel centre here
    return scene


def test_shader_aovs_match_cycles(tmp_path):
    lucent = render_passes(_scene("LUCENT"), tmp_path, "lucent")
    cycles = render_passes(setup_cycles(_scene("CYCLES"), samples=1), tmp_path, "cycles")
    tint, height = lucent["tint"], lucent["height"]
    assert tint.shape == cycles["tint"].shape == (64, 96, 4)
    assert height.shape == cycles["height"].shape == (64, 96)
    written = tint[..., 3] == 1.0
    floor = np.linalg.norm(cycles["Normal"], axis=-1) > 0.5
    assert 500 < written.sum() < 0.5 * written.size and (floor & ~written).sum() > 1000
    assert not tint[~written].any() and not height[~written].any()  # the floor, the sky
    tint_error = np.abs(tint - cycles["tint"])
    height_error = np.abs(height - cycles["height"])
    print(f"tint max {tint_error.max():.2e}, height max {height_error.max():.2e}")
    # Both sample pixel centres: float rounding of the coordinates (measured 4.0e-6, 5.7e-6).
    assert tint_error.max() < 1e-4 and height_error.max() < 1e-4
    assert np.unique(np.round(height[written], 2)).size > 20  # a ramp, not a constant


def test_aovs_past_the_framebuffer_are_left_out_with_a_warning(tmp_path, capsys):
    """Six colour targets a framebuffer (Blender's gpu module): the colour, the two material
    passes asked for (Diffuse Color, Emission) and three AOVs; the others are not registered,
    and the render says so."""
    aovs = [("tint", "COLOR")] + [(f"v{k}", "VALUE") for k in range(2)] + [("height", "VALUE")]
    scene = _scene("LUCENT", aovs)
    scene.view_layers[0].use_pass_diffuse_color = scene.view_layers[0].use_pass_emit = True
    passes = render_passes(scene, tmp_path, "many")
    assert "tint" in passes and "v1" in passes and "height" not in passes
    assert "Diffuse Color" in passes and passes["Diffuse Color"].any()
    assert (
        "at most 3 shader AOVs are written beside the colour and the material passes; "
        "left out: height"
    ) in capsys.readouterr().out  # engine.report prints it
    assert passes["tint"][..., 3].sum() > 500 and not passes["v0"].any()


def test_only_the_input_an_aov_reads_is_compiled():
    """A colour AOV reads its node's Color: an image only the node's Value samples takes no
    texture slot, and an AOV node no view-layer AOV names is not read at all."""
    import bpy

    from lucent.core.aovs import ShaderAov
    from lucent.snapshot.materials import extract_material

    empty_scene(8, 8)
    material = _aov_material("Imaged", 1.0)
    tree = material.node_tree
    image = tree.nodes.new("ShaderNodeTexImage")
    image.image = bpy.data.images.new("unread", 4, 4)
    tint = next(n for n in tree.nodes if n.type == "OUTPUT_AOV" and n.aov_name == "tint")
    tree.links.new(image.outputs["Alpha"], tint.inputs["Value"])
    every = extract_material(material, {}, [])
    assert len(every.texture_slots) == 1 and {g[0] for g in every.aov_graphs} == {"tint", "height"}
    read = extract_material(material, {}, [], (ShaderAov("tint", True),))
    assert read.texture_slots == () and [g[0] for g in read.aov_graphs] == ["tint"]
    assert read.aov_graphs[0][1] is not None and read.aov_graphs[0][2] is None
