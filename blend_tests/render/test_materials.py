"""Base colour from the material: Principled value, Image Texture on a UV map, viewport colour."""

import math

import bpy
import numpy as np

from devkit.builders import (
    add_camera,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
    node_material,
)
from devkit.render_io import render_passes

SUN = 2.0


def _textured_material(image, uv_map=None):
    mat = diffuse_material("Textured", principled=True)
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    tex = nodes.new("ShaderNodeTexImage")
    tex.image = image
    links.new(tex.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    if uv_map:
        uv = nodes.new("ShaderNodeUVMap")
        uv.uv_map = uv_map
        links.new(uv.outputs["UV"], tex.inputs["Vector"])
    return mat


def _quadrant_image(name, values, float_buffer):
    """2x2 blocks of 8x8 texels: bottom-left, bottom-right, top-left, top-right values."""
    image = bpy.data.images.new(name, 16, 16, float_buffer=float_buffer)
    px = np.ones((16, 16, 4), np.float32)
    (bl, br, tl, tr) = values
    px[:8, :8, :3], px[:8, 8:, :3], px[8:, :8, :3], px[8:, 8:, :3] = bl, br, tl, tr
    image.pixels.foreach_set(px.ravel())
    return image


def _render_plane(scene, tmp_path, material, name="r"):
    add_plane(size=2.0, material=material)
    add_light("SUN", energy=SUN)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    scene.lucent.aa_samples = 1
    return render_passes(scene, tmp_path, name)["Combined"]


def test_principled_base_color_value(scene, tmp_path):
    combined = _render_plane(
        scene, tmp_path, diffuse_material(color=(0.2, 0.4, 0.6), principled=True)
    )
    np.testing.assert_allclose(
        combined[32, 32, :3], np.array([0.2, 0.4, 0.6]) * SUN / math.pi, rtol=1e-5
    )


def test_viewport_colour_without_nodes_shader(scene, tmp_path):
    mat = node_material("Plain")
    mat.diffuse_color = (0.3, 0.5, 0.1, 1.0)
    mat.node_tree.nodes.remove(mat.node_tree.nodes["Principled BSDF"])
    combined = _render_plane(scene, tmp_path, mat)
    np.testing.assert_allclose(
        combined[32, 32, :3], np.array([0.3, 0.5, 0.1]) * SUN / math.pi, rtol=1e-5
    )


def test_image_texture_float_and_srgb(scene, tmp_path):
    values = ((0.1, 0.2, 0.3), (0.9, 0.1, 0.1), (0.1, 0.9, 0.1), (0.5, 0.5, 0.5))
    linear = _render_plane(
        scene, tmp_path, _textured_material(_quadrant_image("F", values, True)), "float"
    )
    # Texel blocks are 8 px on screen: quadrant centres are bilinear-exact.
    for (row, col), value in zip(((48, 16), (48, 48), (16, 16), (16, 48)), values, strict=True):
        np.testing.assert_allclose(
            linear[row, col, :3],
            np.array(value) * SUN / math.pi,
            rtol=1e-5,
            err_msg=f"quadrant at {row},{col}",
        )
    scene = empty_scene()
    byte_image = _quadrant_image("B", values, False)
    assert byte_image.colorspace_settings.name == "sRGB"
    srgb = _render_plane(scene, tmp_path, _textured_material(byte_image), "srgb")
    stored = np.round(np.array(values[3]) * 255) / 255  # 8-bit storage, sRGB-encoded
    decoded = np.where(stored <= 0.04045, stored / 12.92, ((stored + 0.055) / 1.055) ** 2.4)
    np.testing.assert_allclose(srgb[16, 48, :3], decoded * SUN / math.pi, rtol=1e-3)


def test_texture_reads_the_named_uv_map(scene, tmp_path):
    values = ((0.1, 0.1, 0.1), (0.8, 0.1, 0.1), (0.1, 0.8, 0.1), (0.1, 0.1, 0.8))
    mat = _textured_material(_quadrant_image("Q", values, True), uv_map="Flipped")
    plane = add_plane(size=2.0, material=mat)
    flipped = plane.data.uv_layers.new(name="Flipped")
    uv = np.empty(len(plane.data.loops) * 2, np.float32)
    plane.data.uv_layers["UVMap"].uv.foreach_get("vector", uv)
    uv = uv.reshape(-1, 2)
    uv[:, 0] = 1.0 - uv[:, 0]  # mirrored in U
    flipped.uv.foreach_set("vector", uv.ravel())
    add_light("SUN", energy=SUN)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    scene.lucent.aa_samples = 1
    combined = render_passes(scene, tmp_path)["Combined"]
    # Mirrored: the screen's bottom-left shows the texture's bottom-right block.
    np.testing.assert_allclose(combined[48, 16, :3], np.array(values[1]) * SUN / math.pi, rtol=1e-5)
