"""Cryptomatte (issue 13; lucent/core/cryptomatte.py) against Cycles' own: the object,
material and asset passes, their ids and coverage per pixel, the manifest in the EXR, the
compositor's Cryptomatte node keying them, and a frame in tiles."""

import math

import bpy
import numpy as np
import OpenEXR
import pytest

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
from devkit.compositing import compositor_output, render_composited
from devkit.render_io import render_passes

SAMPLES = 16
OBJECTS = ("Ball", "Box", "Floor", "Bare")
MATERIALS = ("Red", "Blue", "Ground")
ASSETS = ("Ball", "Floor", "Bare")  # Box is parented to Ball: Ball is its asset


def _scene(engine, samples=SAMPLES):
    scene = empty_scene(96, 64, engine=engine)
    add_plane(size=30.0, material=diffuse_material("Ground"), name="Floor")
    ball = add_sphere(
        location=(-0.9, 0.5, 1.0), material=diffuse_material("Red"), smooth=True, name="Ball"
    )
    box = add_cube(
        size=1.2,
        location=(1.2, -0.2, 0.6),
        rotation=(0.0, 0.0, 0.5),
        material=diffuse_material("Blue"),
        name="Box",
    )
    box.parent = ball
    box.matrix_parent_inverse = ball.matrix_world.inverted()
    add_cube(size=0.6, location=(0.2, -1.5, 0.3), name="Bare")  # no material
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3))
    add_camera(location=(0.0, -7.0, 3.5), rotation=(math.radians(68), 0.0, 0.0), lens=35.0)
    layer = scene.view_layers[0]
    for kind in ("object", "material", "asset"):
        setattr(layer, f"use_pass_cryptomatte_{kind}", True)
    scene.lucent.aa_samples = samples
    return scene


def _kind_passes(passes, prefix):
    return [passes[name] for name in sorted(passes) if name.startswith(prefix)]


def _manifest(path, layer):
    header = OpenEXR.File(str(path)).parts[0].header
    keys = [k for k, v in header.items() if k.endswith("/name") and str(v) == layer]
    assert len(keys) == 1, (layer, sorted(header))
    prefix = keys[0][: -len("name")]
    import json

    assert str(header[prefix + "hash"]) == "MurmurHash3_32"
    assert str(header[prefix + "conversion"]) == "uint32_to_float32"
    return prefix, json.loads(str(header[prefix + "manifest"]))


@pytest.mark.slow
def test_cryptomatte_matches_cycles(tmp_path):
    from lucent.core.cryptomatte import matte

    lucent = render_passes(_scene("LUCENT"), tmp_path, "lucent")
    cycles_scene = setup_cycles(_scene("CYCLES"), SAMPLES, pixel_filter="BLACKMAN_HARRIS")
    cycles = render_passes(cycles_scene, tmp_path, "cycles")
    cycles_scene.cycles.seed = 1  # Cycles against itself: how far 16 samples' edges move
    rerun = render_passes(cycles_scene, tmp_path, "cycles_seed_1")
    for prefix, names in (
        ("CryptoObject", OBJECTS),
        ("CryptoMaterial", MATERIALS),
        ("CryptoAsset", ASSETS),
    ):
        ours, theirs = _kind_passes(lucent, prefix), _kind_passes(cycles, prefix)
        assert len(ours) == len(theirs) == 3  # Levels 6: three passes of two ranks
        # Every id Cycles ranks first somewhere, Lucent ranks first somewhere too.
        assert set(np.unique(ours[0][..., 0])) == set(np.unique(theirs[0][..., 0])), prefix
        for name in names:
            ours_matte, theirs_matte = matte(ours, name), matte(theirs, name)
            rerun_matte = matte(_kind_passes(rerun, prefix), name)
            whole = theirs_matte == 1.0  # every sample of Cycles' saw it
            selected = (ours_matte > 0.5) != (theirs_matte > 0.5)
            error = np.abs(ours_matte - theirs_matte)
            noise = np.abs(rerun_matte - theirs_matte)
            print(
                f"{prefix} {name}: {int(whole.sum())} whole pixels, selection differs at "
                f"{int(selected.sum())} (Cycles' rerun "
                f"{int(((rerun_matte > 0.5) != (theirs_matte > 0.5)).sum())}), mean abs "
                f"{error.mean():.5f} (rerun {noise.mean():.5f})"
            )
            assert whole.sum() > 20, name
            # Where Cycles' matte is whole and so are its neighbours, Lucent's is whole too.
            inner = whole & np.roll(whole, 1, 0) & np.roll(whole, -1, 0)
            inner &= np.roll(whole, 1, 1) & np.roll(whole, -1, 1)
            assert (ours_matte[inner] == 1.0).all(), name
            # At edges both estimate coverage from 16 samples: Lucent is as far from Cycles
            # as Cycles with another seed is (measured 0.0005-0.0030 mean against
            # 0.0005-0.0030, 3-10 pixels of 6144 on the other side of 0.5 against 2-8).
            rerun_selected = (rerun_matte > 0.5) != (theirs_matte > 0.5)
            assert error.mean() < 1.5 * noise.mean() + 1e-4, name
            assert selected.sum() <= 2 * rerun_selected.sum() + 3, name
        # The coverage of a pixel's ranks sums to the share of it that shows a surface.
        total = sum(p[..., 1] + p[..., 3] for p in ours)
        cycles_total = sum(p[..., 1] + p[..., 3] for p in theirs)
        assert total.max() <= 1.0 + 1e-5 and np.abs(total - cycles_total).mean() < 0.006
        # Ranks fall in coverage, across passes too (sorted on the GPU as samples add).
        coverages = np.concatenate([p[..., 1::2] for p in ours], axis=-1)
        assert (np.diff(coverages, axis=-1) <= 0.0).all()
    _prefix, manifest = _manifest(tmp_path / "lucent.exr", "ViewLayer.CryptoObject")
    _prefix, cycles_manifest = _manifest(tmp_path / "cycles.exr", "ViewLayer.CryptoObject")
    assert set(manifest) == set(OBJECTS)
    assert all(cycles_manifest[name] == manifest[name] for name in OBJECTS)


def test_the_compositor_keys_the_cryptomatte(tmp_path):
    """The compositor's Cryptomatte node, given names, keys Lucent's passes: its matte is the
    coverage the passes hold for those names."""

    from lucent.core.cryptomatte import matte

    scene = _scene("LUCENT", samples=4)
    tree, output = compositor_output(scene, "Matte")
    node = tree.nodes.new("CompositorNodeCryptomatteV2")
    node.source = "RENDER"
    node.scene = scene
    node.layer_name = "ViewLayer.CryptoObject"
    node.matte_id = "Box,Bare"
    tree.links.new(node.outputs["Matte"], output.inputs[0])
    scene.render.use_compositing = True
    passes = render_passes(scene, tmp_path, "passes")
    keyed = render_composited(scene, tmp_path / "matte.exr")[..., 0]
    objects = _kind_passes(passes, "CryptoObject")
    expected = matte(objects, "Box") + matte(objects, "Bare")
    assert (expected == 1.0).sum() > 100 and (expected == 0.0).sum() > 1000
    np.testing.assert_allclose(keyed, expected, atol=1e-6)


def test_cryptomatte_in_tiles_is_the_frame_in_one_piece(tmp_path):
    whole = render_passes(_scene("LUCENT", samples=4), tmp_path, "whole")
    scene = _scene("LUCENT", samples=4)
    scene.lucent.tile_size = 40
    tiled = render_passes(scene, tmp_path, "tiled")
    names = [name for name in whole if name.startswith("Crypto")]
    assert len(names) == 9
    for name in names:
        np.testing.assert_array_equal(tiled[name], whole[name], err_msg=name)


def _glass_scene(engine):
    """A blended plane of alpha 0.4 in front of a cube: each covers its share."""
    scene = empty_scene(64, 48, engine=engine)
    add_cube(size=1.5, location=(0.0, 1.0, 0.0), material=diffuse_material("Back"), name="Back")
    glass = diffuse_material("Glass", principled=True)
    glass.node_tree.nodes["Principled BSDF"].inputs["Alpha"].default_value = 0.4
    glass.surface_render_method = "BLENDED"
    add_plane(
        size=3.0,
        location=(0.0, -1.0, 0.0),
        rotation=(math.radians(90), 0, 0),
        material=glass,
        name="Glass",
    )
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3))
    add_camera(location=(0.0, -6.0, 0.0), rotation=(math.radians(90), 0.0, 0.0), lens=50.0)
    scene.view_layers[0].use_pass_cryptomatte_object = True
    scene.lucent.aa_samples = SAMPLES
    return scene


@pytest.mark.slow
def test_a_blended_surface_covers_its_alpha_share(tmp_path):
    """Cycles gives a transparent surface (1 - transparency) of the samples and what is
    behind it the rest; Lucent dithers a blended alpha in the id draw to the same shares."""
    from lucent.core.cryptomatte import matte

    lucent = _kind_passes(render_passes(_glass_scene("LUCENT"), tmp_path, "l"), "CryptoObject")
    cycles_scene = setup_cycles(_glass_scene("CYCLES"), SAMPLES, pixel_filter="BLACKMAN_HARRIS")
    cycles = _kind_passes(render_passes(cycles_scene, tmp_path, "c"), "CryptoObject")
    behind = matte(cycles, "Back") > 0.3  # the cube behind the glass
    assert behind.sum() > 100
    for name in ("Glass", "Back"):
        ours, theirs = matte(lucent, name)[behind], matte(cycles, name)[behind]
        print(f"{name}: Lucent {ours.mean():.3f}, Cycles {theirs.mean():.3f} ({behind.sum()} px)")
        # 16 samples a pixel: each pixel's share is noisy, their mean is not (measured 0.399
        # against 0.400 for the glass, 0.566 against 0.571 behind it, edges included).
        assert abs(ours.mean() - theirs.mean()) < 0.02
    assert abs(matte(lucent, "Glass")[behind].mean() - 0.4) < 0.02


def _moving(engine, method="ACCUMULATE"):
    """The scene with the ball (and the box parented to it) moving 1.2 m across the frame in
    a frame's time (both engines evaluate the same keys), motion blur over half a frame; the
    box also turns a quarter of a turn (Lucent's `method` of motion blur)."""
    scene = _scene(engine)
    box = bpy.data.objects["Box"]
    for frame, angle in ((1, 0.0), (2, 1.5707963)):
        box.rotation_euler.z = angle
        box.keyframe_insert("rotation_euler", frame=frame)
    ball = bpy.data.objects["Ball"]
    for frame, x in ((1, -1.5), (2, -0.3)):
        ball.location.x = x
        ball.keyframe_insert("location", frame=frame)
    scene.frame_set(1)
    scene.render.use_motion_blur = True
    scene.render.motion_blur_shutter = 0.5
    scene.lucent.motion_blur_method = method
    return scene


@pytest.mark.slow
@pytest.mark.parametrize("method", ["ACCUMULATE", "RECONSTRUCT"])
def test_motion_blurred_cryptomatte_covers_the_shutter_as_cycles(tmp_path, method):
    """A moving ball's matte is its coverage over the shutter, as Cycles' is over its samples
    at every time: in time steps, every step's samples (before, the nearest step's alone);
    reconstructed, each sample's ids drawn at its own time of the shutter (before, the
    frame's instant)."""
    from lucent.core.cryptomatte import matte

    lucent = render_passes(_moving("LUCENT", method), tmp_path, "lucent")
    cycles_scene = setup_cycles(_moving("CYCLES"), SAMPLES, pixel_filter="BLACKMAN_HARRIS")
    cycles = render_passes(cycles_scene, tmp_path, "cycles")
    cycles_scene.cycles.seed = 1
    rerun = render_passes(cycles_scene, tmp_path, "cycles_seed_1")
    for name in ("Ball", "Box"):
        ours = matte(_kind_passes(lucent, "CryptoObject"), name)
        theirs = matte(_kind_passes(cycles, "CryptoObject"), name)
        again = matte(_kind_passes(rerun, "CryptoObject"), name)
        streak = (theirs > 0.02) & (theirs < 0.98)  # where the motion blurs it
        error, noise = np.abs(ours - theirs).mean(), np.abs(again - theirs).mean()
        print(
            f"{name}: {int(streak.sum())} blurred pixels, mean abs {error:.4f} "
            f"(Cycles' rerun {noise:.4f})"
        )
        assert streak.sum() > 100, name
        assert error < 1.5 * noise + 0.002, name
    total = sum(p[..., 1] + p[..., 3] for p in _kind_passes(lucent, "CryptoObject"))
    assert total.max() <= 1.0 + 1e-5
