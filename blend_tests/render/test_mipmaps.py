"""Minified textures against Cycles: a fine 8-bit checker tiled on a ground plane running to
the horizon. Cycles averages the texels under a pixel with its many samples; Lucent reads the
mip level of the pixel's footprint (trilinear), so it agrees with Cycles far away, where
bilinear lookups alias. And past the texture budget the image loses its top level with a
warning, and the frame renders."""

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_light, add_plane, empty_scene, node_material
from devkit.comparison_scene import setup_cycles
from devkit.render_io import render_passes

SIZE = (96, 48)
AA_SAMPLES = 4  # few samples, where mipmaps matter: without them 12.5 % against Cycles


def _checker_material(size=128):
    image = bpy.data.images.new("Fine checker", size, size, alpha=True)
    ij = np.indices((size, size)).sum(axis=0) % 2
    pixels = np.ones((size, size, 4), np.float32)
    pixels[..., 0] = np.where(ij, 0.9, 0.05)
    pixels[..., 1] = np.where(ij, 0.7, 0.1)
    pixels[..., 2] = np.where(ij, 0.2, 0.6)
    image.pixels.foreach_set(pixels.ravel())
    mat = node_material("Fine checker")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    tex = nodes.new("ShaderNodeTexImage")
    tex.image = image
    links.new(tex.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    nodes["Principled BSDF"].inputs["Specular IOR Level"].default_value = 0.0
    return mat


def _build(engine, image_size=128):
    scene = empty_scene(*SIZE, engine=engine)
    add_plane(size=40.0, material=_checker_material(image_size))
    add_light("SUN", energy=2.0, rotation=(0.3, 0.1, 0.0), angle=0.0)
    add_camera(location=(0.0, -20.0, 1.2), rotation=(1.50, 0.0, 0.0), lens=35.0)
    return scene


def _lucent(tmp_path, name, image_size=128, **settings):
    scene = _build("LUCENT", image_size)
    scene.lucent.aa_samples = AA_SAMPLES
    for key, value in settings.items():
        setattr(scene.lucent, key, value)
    return render_passes(scene, tmp_path, name)["Combined"][..., :3]


@pytest.mark.slow
def test_minified_texture_matches_cycles(tmp_path):
    cycles = setup_cycles(_build("CYCLES"), 256, pixel_filter="BLACKMAN_HARRIS")
    reference = render_passes(cycles, tmp_path, "cycles")["Combined"][..., :3]
    lucent = _lucent(tmp_path, "lucent")
    ground = reference.sum(axis=-1) > 1e-3
    err = np.abs(lucent[ground] - reference[ground]) / reference[ground].mean()
    print(f"minified checker vs Cycles: mean {100 * err.mean():.2f} %")
    assert err.mean() < 0.08  # measured 6.0 % (aliasing at 4 samples; 2.9 % at 64)


def test_past_the_texture_budget_images_shrink_with_a_warning(tmp_path, capfd):
    """A 1024 x 1024 8-bit image (a 6 MiB atlas) under a 1 MiB budget: drawn from its 256 x
    256 level, with a warning, and the picture (minified past that level) is the same."""
    full = _lucent(tmp_path, "full", image_size=1024)
    captured = capfd.readouterr()
    assert "over the budget" not in captured.out + captured.err
    shrunk = _lucent(tmp_path, "shrunk", image_size=1024, texture_budget_mb=1)
    captured = capfd.readouterr()
    assert "over the budget of 1 MiB: 1 image(s)" in captured.out + captured.err
    # Everywhere on this ground the one-texel checker is minified past level 2, so the levels
    # the budget keeps draw the same picture.
    np.testing.assert_allclose(shrunk, full, atol=1e-6)
