"""Tangent-space normal maps (thesis 7.1.3) from Blender's Normal Map node, against Cycles
with max bounces 0: a random 8-bit normal map on two planes, one with mirrored UVs (the
MikkTSpace bitangent sign), and a strength of 0.6 on a third, under a sun; Lambert materials
(Specular IOR Level 0), so only the normals differ. Includes Cycles' bump shadowing term
(Conty Estevez et al. 2019), which darkens a mapped diffuse surface by up to ~1 % here."""

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_light, add_plane, empty_scene, node_material
from devkit.comparison_scene import render_against_cycles

SIZE = (96, 32)


def _normal_image():
    rng = np.random.default_rng(5)
    image = bpy.data.images.new("Normals", 4, 4, alpha=True)
    # Before the pixels: changing a generated image's colour space regenerates its pixels.
    image.colorspace_settings.name = "Non-Color"
    pixels = np.ones((4, 4, 4))
    pixels[..., :2] = rng.uniform(0.25, 0.75, (4, 4, 2))
    pixels[..., 2] = rng.uniform(0.7, 1.0, (4, 4))
    image.pixels.foreach_set(pixels.astype(np.float32).ravel())
    return image


def _material(image, strength):
    mat = node_material(f"NormalMapped {strength}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.7, 0.7, 0.7, 1.0)
    bsdf.inputs["Specular IOR Level"].default_value = 0.0
    tex = nodes.new("ShaderNodeTexImage")
    tex.image = image
    normal_map = nodes.new("ShaderNodeNormalMap")
    normal_map.inputs["Strength"].default_value = strength
    links.new(tex.outputs["Color"], normal_map.inputs["Color"])
    links.new(normal_map.outputs["Normal"], bsdf.inputs["Normal"])
    return mat


def _scene(engine):
    scene = empty_scene(*SIZE, engine=engine)
    image = _normal_image()
    for i, (strength, mirrored) in enumerate(((1.0, False), (1.0, True), (0.6, False))):
        plane = add_plane(
            size=1.8, material=_material(image, strength), location=(2.0 * (i - 1), 0, 0)
        )
        plane.name = f"plane {i}"
        if mirrored:
            uv = plane.data.uv_layers.active.data
            coords = np.empty(len(uv) * 2, np.float32)
            uv.foreach_get("uv", coords)
            coords[0::2] = 1.0 - coords[0::2]
            uv.foreach_set("uv", coords)
    add_light("SUN", energy=3.0, rotation=(0.6, 0.3, 0.4), angle=0.0)
    add_camera(location=(0, 0, 6), ortho_scale=6.0)
    return scene


@pytest.mark.slow
@pytest.mark.xfail(
    bpy.app.version < (4, 5, 0),
    reason="Lucent follows Cycles 4.5 and 5.0 (Strength in tangent space, the GGX bump "
    "shadowing term); Blender 4.2's Cycles differs by 0.68 % mean on this scene",
    strict=True,
)
def test_normal_maps_match_cycles(tmp_path):
    cycles, lucent, covered = render_against_cycles(_scene, tmp_path)
    flat = 0.7 * 3.0 * np.cos(0.6) * np.cos(0.3) / np.pi  # what an unmapped plane would show
    ref = cycles[..., :3][covered]
    assert np.abs(ref - flat).max() > 0.05  # the map really tilts the normals
    err = np.abs(lucent[..., :3][covered] - ref) / ref.mean()
    print(
        f"normal maps vs Cycles: mean {100 * err.mean():.3f} %, p99 {100 * np.percentile(err, 99):.3f} %"
    )
    # Measured: mean 0.004 %, p99 0.025 % (Cycles' bump shadowing term included).
    assert err.mean() < 0.001 and np.percentile(err, 99) < 0.005, (err.mean(), err.max())


def _space_material(image, space, strength):
    mat = _material(image, strength)
    mat.name = f"NormalMapped {space} {strength}"
    mat.node_tree.nodes["Normal Map"].space = space
    return mat


def _spaces_scene(engine):
    """Object, Blender-object (y and z flipped) and world space, on planes rotated and scaled
    (the object spaces go through the normal matrix), one at strength 0.5."""
    scene = empty_scene(*SIZE, engine=engine)
    image = _normal_image()
    cases = (("OBJECT", 1.0), ("BLENDER_OBJECT", 1.0), ("WORLD", 0.5))
    for i, (space, strength) in enumerate(cases):
        plane = add_plane(
            size=1.8,
            material=_space_material(image, space, strength),
            location=(2.0 * (i - 1), 0, 0),
        )
        plane.name = f"plane {space}"
        plane.rotation_euler = (0.25, -0.2, 0.7)
        plane.scale = (1.0, 0.6, 1.3)
    add_light("SUN", energy=3.0, rotation=(0.6, 0.3, 0.4), angle=0.0)
    add_camera(location=(0, 0, 6), ortho_scale=6.0)
    return scene


@pytest.mark.slow
def test_object_and_world_space_normal_maps_match_cycles(tmp_path):
    """Drawn with the mesh normal instead (before this was built) it measured 70 % mean."""
    cycles, lucent, covered = render_against_cycles(_spaces_scene, tmp_path)
    ref = cycles[..., :3][covered]
    err = np.abs(lucent[..., :3][covered] - ref) / ref.mean()
    print(
        f"object/world normal maps vs Cycles: mean {100 * err.mean():.3f} %, "
        f"p99 {100 * np.percentile(err, 99):.3f} %"
    )
    assert err.mean() < 0.002 and np.percentile(err, 99) < 0.01, (err.mean(), err.max())
