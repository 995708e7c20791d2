"""Every view layer rendered with its own collections and passes (issue 13, point 2): Blender
calls the engine once per layer with that layer's depsgraph; a holdout collection cuts its
objects out (alpha 0, as Cycles). (Single Layer is Blender's: it applies to renders from the
interface only, not to bpy or command-line renders.)"""

import bpy
import numpy as np
import OpenEXR

from devkit.builders import (
    add_camera,
    add_cube,
    add_light,
    add_sphere,
    diffuse_material,
    empty_scene,
)
from devkit.comparison_scene import setup_cycles
from devkit.render_io import prepare_output, render_passes


def _layers_scene():
    """A red cube in collection A (left), a blue sphere in B (right); layer One without B,
    layer Two with A as a holdout and the Normal pass."""
    scene = empty_scene(32, 32)
    collections = {}
    for name in ("A", "B"):
        collections[name] = bpy.data.collections.new(name)
        scene.collection.children.link(collections[name])
    cube = add_cube(
        size=2.0, material=diffuse_material("C", (0.8, 0.1, 0.1)), location=(-1.5, 0, 0)
    )
    sphere = add_sphere(
        radius=1.0, material=diffuse_material("S", (0.1, 0.1, 0.8)), location=(1.5, 0, 0)
    )
    for obj, name in ((cube, "A"), (sphere, "B")):
        scene.collection.objects.unlink(obj)
        collections[name].objects.link(obj)
    add_light("SUN", energy=3.0)
    add_camera(location=(0, 0, 6), ortho_scale=8.0)
    scene.lucent.aa_samples = 1
    one = scene.view_layers[0]
    one.name = "One"
    two = scene.view_layers.new("Two")
    one.layer_collection.children["B"].exclude = True
    two.layer_collection.children["A"].holdout = True
    two.use_pass_normal = True
    return scene


def _read_layers(path) -> dict:
    """{(layer, pass): (h, w, channels) top row first} from a multilayer EXR."""
    exr = OpenEXR.File(str(path), separate_channels=True)
    channels = {n: np.asarray(c.pixels) for part in exr.parts for n, c in part.channels.items()}
    out = {}
    for name in sorted(channels):
        layer, render_pass, _channel = name.split(".")
        out.setdefault((layer, render_pass), []).append(name)
    order = {"R": 0, "G": 1, "B": 2, "A": 3, "X": 0, "Y": 1, "Z": 2}
    return {
        key: np.stack([channels[n] for n in sorted(names, key=lambda n: order[n[-1]])], axis=-1)
        for key, names in out.items()
    }


def test_each_view_layer_has_its_collections_and_passes(tmp_path):
    scene = _layers_scene()
    prepare_output(scene, tmp_path, "layers")
    bpy.ops.render.render(write_still=True)
    layers = _read_layers(tmp_path / "layers.exr")
    assert set(layers) == {("One", "Combined"), ("Two", "Combined"), ("Two", "Normal")}
    one, two = layers[("One", "Combined")], layers[("Two", "Combined")]
    left, right = (slice(12, 20), slice(7, 13)), (slice(14, 18), slice(20, 24))
    # One: the red cube, no sphere (its collection excluded).
    assert (one[left][..., 0] > 0.3).all() and (one[left][..., 2] < 0.2).all()
    assert np.abs(one[right][..., :3] - one[2, 16, :3]).max() < 1e-6  # the world there
    # Two: the blue sphere; the cube a holdout: cut out, alpha 0.
    assert (two[right][..., 2] > 0.3).all() and (two[left][..., 3] == 0.0).all()
    assert (two[2:4, 2:4, 3] == 1.0).all()  # the world elsewhere
    normal = layers[("Two", "Normal")]
    assert np.allclose(normal[16, 22], (0.0, 0.0, 1.0), atol=0.1)  # the sphere's top


def _indirect_only_scene(engine):
    """A blue sphere in an Indirect Only collection over a grey ground, a sun from the side:
    Cycles leaves the sphere out of camera rays and keeps its shadow."""
    scene = empty_scene(64, 48, engine=engine)
    collection = bpy.data.collections.new("Indirect")
    scene.collection.children.link(collection)
    add_cube(size=12.0, material=diffuse_material("G", (0.8, 0.8, 0.8)), location=(0, 0, -6))
    sphere = add_sphere(
        radius=1.0, material=diffuse_material("S", (0.1, 0.1, 0.8)), location=(0, 0, 1.5)
    )
    scene.collection.objects.unlink(sphere)
    collection.objects.link(sphere)
    add_light("SUN", energy=3.0, rotation=(0.5, 0.0, 0.0))
    add_camera(location=(0, 0, 8), ortho_scale=8.0)
    scene.view_layers[0].layer_collection.children["Indirect"].indirect_only = True
    return scene


def test_an_indirect_only_collection_casts_shadows_unseen_as_in_cycles(tmp_path):
    lucent = _indirect_only_scene("LUCENT")
    lucent.lucent.aa_samples = 4
    ours = render_passes(lucent, tmp_path, "lucent")["Combined"]
    cycles = setup_cycles(_indirect_only_scene("CYCLES"), 16, pixel_filter="BLACKMAN_HARRIS")
    theirs = render_passes(cycles, tmp_path, "cycles")["Combined"]
    grey = np.abs(ours[..., 0] - ours[..., 2])
    assert grey.max() < 1e-3  # no blue sphere: the camera does not see it
    shadow = theirs[..., 0] < 0.05
    # Beyond the pixel filter's reach of the shadow's outline (Blackman-Harris 1.5 px; 4 AA
    # samples against 16 there), the frames agree.
    outline = np.abs(np.diff(shadow.astype(int), axis=0, prepend=0)) + np.abs(
        np.diff(shadow.astype(int), axis=1, prepend=0)
    )
    near = np.zeros_like(shadow)
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            near |= np.roll(outline > 0, (dy, dx), axis=(0, 1))
    inside = shadow & ~near
    assert inside.sum() > 50 and (ours[..., 0][inside] < 0.01).all()  # the sphere's shadow
    assert np.abs(ours[..., :3] - theirs[..., :3])[~near].max() < 2e-3
