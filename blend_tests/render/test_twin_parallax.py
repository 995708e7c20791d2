"""shaders/surface/parallax.glsl on the GPU against its float64 twin
(lucent.reference.parallax.pom_hit): a plane whose Emission Color is its UV, its relief a
height image through a Displacement node (Displacement Only), rendered with no light, so each
pixel's colour is the uv where the shader's search met the relief; the twin searches the same
bilinear image from the same base point and view. With a zero Scale the pixels are their base
uv (the camera's rays checked first)."""

import math

import bpy
import numpy as np

from devkit.builders import add_camera, add_plane, empty_scene, node_material
from devkit.render_io import render_passes
from lucent.reference.parallax import pom_hit

SIZE = (96, 96)
TEXELS = 48
MIDLEVEL, SCALE = 0.5, 0.3


def _height_image():
    y, x = (np.mgrid[0:TEXELS, 0:TEXELS] + 0.5) / TEXELS
    f = np.sin(2 * np.pi * (2 * x + y)) + 0.5 * np.sin(2 * np.pi * (3 * y - x) + 1.0)
    return (f - f.min()) / (f.max() - f.min())


def _scene(scale):
    scene = empty_scene(*SIZE)
    scene.lucent.aa_samples = 1
    mat = node_material(f"UV relief {scale}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    bsdf.inputs["Specular IOR Level"].default_value = 0.0
    bsdf.inputs["Emission Strength"].default_value = 1.0
    links.new(nodes.new("ShaderNodeTexCoord").outputs["UV"], bsdf.inputs["Emission Color"])
    image = bpy.data.images.new(f"height {scale}", TEXELS, TEXELS, float_buffer=True)
    image.colorspace_settings.name = "Non-Color"
    pixels = np.ones((TEXELS, TEXELS, 4), np.float32)
    pixels[..., :3] = _height_image()[..., None]
    image.pixels.foreach_set(pixels.ravel())
    texture = nodes.new("ShaderNodeTexImage")
    texture.image = image
    displacement = nodes.new("ShaderNodeDisplacement")
    displacement.inputs["Midlevel"].default_value = MIDLEVEL
    displacement.inputs["Scale"].default_value = scale
    links.new(texture.outputs["Color"], displacement.inputs["Height"])
    links.new(displacement.outputs[0], nodes["Material Output"].inputs["Displacement"])
    mat.displacement_method = "DISPLACEMENT"
    add_plane(size=2.0, material=mat)
    add_camera(location=(0.0, -1.6, 1.6), rotation=(math.radians(45), 0.0, 0.0), lens=35)
    return scene


def _base_points(scene):
    """Each pixel centre's ray: (uv where it meets the plane z = 0, V towards the eye, hit)."""
    bpy.context.view_layer.update()  # the camera's matrix_world
    camera = scene.camera
    matrix = np.array(camera.matrix_world)
    frame = np.array([tuple(v) for v in camera.data.view_frame(scene=scene)])  # TR BR BL TL
    right, bottom_left, top_left = frame[0], frame[2], frame[3]
    w, h = SIZE
    i, j = np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h)
    local = (
        bottom_left[None, None]
        + i[..., None] * (right - top_left)[None, None]
        + j[..., None] * (top_left - bottom_left)[None, None]
    )
    origin = matrix[:3, 3]
    d = local.reshape(-1, 3) @ matrix[:3, :3].T
    s = -origin[2] / d[:, 2]
    P = origin + s[:, None] * d
    V = origin - P
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    uv = (P[:, :2] + 1.0) / 2.0
    on_plane = np.all((uv > 0.02) & (uv < 0.98), axis=1)
    return uv, V, on_plane


def _rendered_uv(scene, folder, name):
    """(pixels, 2) the render's red and green, rows bottom-up as _base_points's."""
    return render_passes(scene, folder, name)["Combined"][::-1, :, :2].reshape(-1, 2)


def test_parallax_gpu_matches_twin(tmp_path):
    flat_scene = _scene(0.0)
    uv0, V, on_plane = _base_points(flat_scene)
    flat = _rendered_uv(flat_scene, tmp_path, "flat")
    np.testing.assert_allclose(flat[on_plane], uv0[on_plane], atol=2e-4)  # the rays agree
    relief = _rendered_uv(_scene(SCALE), tmp_path, "relief")
    low_high = ((0.0 - MIDLEVEL) * SCALE, (1.0 - MIDLEVEL) * SCALE)
    twin = pom_hit(_height_image(), uv0, V, MIDLEVEL, SCALE, 2.0, low_high=low_high)
    inside = on_plane & np.all((twin > 0.01) & (twin < 0.99), axis=1)
    err = np.linalg.norm(relief[inside] - twin[inside], axis=1) * TEXELS
    moved = np.linalg.norm(twin[inside] - uv0[inside], axis=1) * TEXELS
    print(
        f"texels moved: mean {moved.mean():.2f}; GPU vs twin: median {np.median(err):.4f}, "
        f"p90 {np.percentile(err, 90):.4f}, max {err.max():.3f}"
    )
    assert inside.sum() > 2000 and moved.mean() > 1.0  # the relief really moves the uv
    # Measured median < 1e-4, p90 0.010, 1.1 % of pixels past half a texel, max 4.7 texels
    # (float32 against float64 either side of a crossing the ray grazes: one takes the next
    # layer of the relief).
    assert np.median(err) < 0.01 and np.percentile(err, 90) < 0.05
    assert np.mean(err > 0.5) < 0.03
