"""The data passes (issue 13, point 1; lucent/core/passes.py) against Cycles' own: Depth,
Mist, Normal, Position, Object Index, Material Index, Vector, Environment, Ambient Occlusion,
Diffuse Color and Emission, registered under Blender's
names and written to the multilayer EXR, in tiles as in one piece. Cycles samples pixel centres here (a 0.01 px filter), as
Lucent's data pass does, so pixels compare one to one."""

import math

import numpy as np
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

PASSES = ("Depth", "Mist", "Normal", "Position", "Object Index", "Material Index")


def _scene(engine, falloff):
    scene = empty_scene(96, 64, engine=engine)
    floor = add_plane(size=30.0, material=diffuse_material("Floor"))
    sphere = add_sphere(location=(-0.9, 0.5, 1.0), material=diffuse_material("Red"), smooth=True)
    cube = add_cube(
        size=1.2,
        location=(1.2, -0.2, 0.6),
        rotation=(0.0, 0.0, 0.5),
        material=diffuse_material("B"),
    )
    floor.pass_index, sphere.pass_index, cube.pass_index = 1, 3, 7
    sphere.active_material.pass_index, cube.active_material.pass_index = 5, 2
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3))
    add_camera(location=(0.0, -7.0, 3.5), rotation=(math.radians(68), 0.0, 0.0), lens=35.0)
    layer = scene.view_layers[0]
    for flag in ("z", "mist", "normal", "position", "object_index", "material_index"):
        setattr(layer, f"use_pass_{flag}", True)
    mist = scene.world.mist_settings
    mist.start, mist.depth, mist.falloff = 3.0, 12.0, falloff
    scene.lucent.aa_samples = 1
    return scene


def _interior(index):
    """Interior pixels: the same object over the 3 x 3 neighbourhood in Cycles' index pass."""
    padded = np.pad(index, 1, mode="edge")
    same = np.ones_like(index, dtype=bool)
    height, width = index.shape
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            same &= padded[1 + dy : 1 + dy + height, 1 + dx : 1 + dx + width] == index
    return same


@pytest.mark.parametrize("falloff", ["QUADRATIC", "LINEAR", "INVERSE_QUADRATIC"])
def test_data_passes_match_cycles(tmp_path, falloff):
    lucent = render_passes(_scene("LUCENT", falloff), tmp_path, "lucent")
    cycles_scene = setup_cycles(_scene("CYCLES", falloff), samples=4)
    cycles = render_passes(cycles_scene, tmp_path, "cycles")
    for name in PASSES:
        assert name in lucent and lucent[name].shape == cycles[name].shape, name
    index = cycles["Object Index"]
    hit = np.linalg.norm(cycles["Normal"], axis=-1) > 0.5
    interior = _interior(index) & hit
    assert interior.sum() > 0.5 * index.size and set(np.unique(index[interior])) == {1.0, 3.0, 7.0}

    cosine = np.sum(lucent["Normal"][interior] * cycles["Normal"][interior], axis=-1)
    angle = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    depth = np.abs(lucent["Depth"][interior] / cycles["Depth"][interior] - 1.0)
    position = np.linalg.norm(lucent["Position"][interior] - cycles["Position"][interior], axis=-1)
    mist = np.abs(lucent["Mist"] - cycles["Mist"])
    print(
        f"{falloff}: normal {angle.mean():.3f} deg mean, depth {100 * depth.mean():.4f} %, "
        f"position {position.mean():.2e} m, mist {mist[interior].mean():.5f} mean "
        f"{mist[interior].max():.5f} max"
    )
    assert angle.mean() < 1.0  # the target; measured 0.07 deg (facets against smooth)
    assert depth.mean() < 1e-3  # 0.1 %
    assert position.mean() < 1e-3 * 7.0
    assert mist[interior].max() < 0.01
    assert (mist[~hit] == 0.0).all() and (lucent["Mist"][~hit] == 1.0).all()
    np.testing.assert_array_equal(lucent["Object Index"][interior], index[interior])
    np.testing.assert_array_equal(
        lucent["Material Index"][interior], cycles["Material Index"][interior]
    )


def test_a_pass_nobody_asked_for_is_not_drawn(tmp_path, monkeypatch):
    """Without Normal, Position, an index or Mist there is no data pass in the frame."""
    import json

    monkeypatch.setenv("LUCENT_STATS", str(tmp_path / "stats.jsonl"))
    scene = _scene("LUCENT", "LINEAR")
    layer = scene.view_layers[0]
    passes = render_passes(scene, tmp_path, "all")
    drawn = json.loads((tmp_path / "stats.jsonl").read_text().splitlines()[-1])["passes"]
    assert "data_passes" in [p["name"] for p in drawn]
    for flag in ("mist", "normal", "position", "object_index", "material_index"):
        setattr(layer, f"use_pass_{flag}", False)
    plain = render_passes(scene, tmp_path, "plain")
    drawn = json.loads((tmp_path / "stats.jsonl").read_text().splitlines()[-1])["passes"]
    assert "data_passes" not in [p["name"] for p in drawn]
    assert set(plain) == {"Combined", "Depth"}
    np.testing.assert_array_equal(plain["Combined"], passes["Combined"])


def test_the_passes_panel_draws_what_lucent_writes():
    """Under Blender's Passes: the flags of the passes Lucent writes, nothing else; Blender's
    Mist Pass, Cryptomatte and Shader AOV panels shown for Lucent as for EEVEE."""
    from types import SimpleNamespace

    import bpy

    import lucent.ui_passes as ui_passes
    from devkit.panels import PanelRecorder

    scene = empty_scene(8, 8)
    body = []
    context = SimpleNamespace(view_layer=scene.view_layers[0], scene=scene)
    ui_passes.LUCENT_PT_passes_data.draw(SimpleNamespace(layout=PanelRecorder(body)), context)
    assert body == [
        "use_pass_z",
        "use_pass_mist",
        "use_pass_normal",
        "use_pass_position",
        "use_pass_object_index",
        "use_pass_material_index",
        "use_pass_vector",
        "use_pass_environment",
        "use_pass_diffuse_color",
        "use_pass_emit",
        "use_pass_diffuse_direct",
        "use_pass_glossy_color",
        "use_pass_glossy_direct",
        "use_pass_shadow",
        "use_pass_ambient_occlusion",
    ]
    # Blender's Cryptomatte (Object, Material, Asset, Levels) and Shader AOV panels too.
    for name in (
        "VIEWLAYER_PT_layer_passes",
        "EEVEE_WORLD_PT_mist",
        "VIEWLAYER_PT_layer_passes_cryptomatte",
        "VIEWLAYER_PT_layer_passes_aov",
    ):
        assert "LUCENT" in getattr(bpy.types, name).COMPAT_ENGINES
    # EEVEE's own Data panel (named so in 4.2 and 5.0, eevee_next in 4.5) lists passes
    # Lucent does not write: it stays EEVEE's.
    for name in (
        "VIEWLAYER_PT_eevee_layer_passes_data",
        "VIEWLAYER_PT_eevee_next_layer_passes_data",
    ):
        panel = getattr(bpy.types, name, None)
        assert panel is None or "LUCENT" not in panel.COMPAT_ENGINES


def _moving_scene(engine):
    """A floor, a cube crossing it and turning, a camera dollying: frame 2 of 1 to 3."""
    scene = empty_scene(96, 64, engine=engine)
    add_plane(size=30.0, material=diffuse_material("Floor"))
    cube = add_cube(size=1.2, location=(-1.0, 0.0, 0.6), material=diffuse_material("B"))
    camera = add_camera(location=(0.0, -7.0, 3.5), rotation=(math.radians(68), 0.0, 0.0))
    for frame, x, turn, camera_x in ((1, -1.5, 0.0, -0.3), (3, 1.5, 0.8, 0.3)):
        cube.location.x, cube.rotation_euler.z = x, turn
        cube.keyframe_insert("location", frame=frame)
        cube.keyframe_insert("rotation_euler", frame=frame)
        camera.location.x = camera_x
        camera.keyframe_insert("location", frame=frame)
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3))
    scene.frame_set(2)
    layer = scene.view_layers[0]
    layer.use_pass_vector = layer.use_pass_object_index = True
    scene.lucent.aa_samples = 1
    return scene


def test_the_vector_pass_matches_cycles():
    """Blender's Vector pass (where a point was a frame before minus where it is, where it is
    minus where it will be a frame after, in pixels): a moving, turning cube seen by a moving
    camera, on interior pixels within 0.1 px of Cycles'."""
    import tempfile
    from pathlib import Path

    folder = Path(tempfile.mkdtemp())
    lucent = render_passes(_moving_scene("LUCENT"), folder, "lucent")
    cycles = render_passes(setup_cycles(_moving_scene("CYCLES"), samples=1), folder, "cycles")
    interior = _interior(cycles["Object Index"])
    interior &= np.linalg.norm(cycles["Normal"], axis=-1) > 0.5
    error = np.abs(lucent["Vector"] - cycles["Vector"])[interior]
    moving = np.abs(cycles["Vector"][interior]).max()
    print(
        f"vector: {error.mean():.4f} px mean, {error.max():.4f} px max; motion up to {moving:.1f} px"
    )
    assert moving > 5.0  # the cube and the camera do move
    assert error.mean() < 0.1 and error.max() < 0.5


def test_the_passes_of_a_frame_in_tiles_are_the_frame_in_one_piece(tmp_path):
    """Tiles (core/tiles.py) crop the Vector pass's frame-before and frame-after projections
    as their own: the passes of the moving scene in six tiles are the frame's in one."""
    scene = _moving_scene("LUCENT")
    for flag in ("mist", "normal", "position"):
        setattr(scene.view_layers[0], f"use_pass_{flag}", True)
    whole = render_passes(scene, tmp_path, "whole")
    scene.lucent.tile_size = 40
    tiled = render_passes(scene, tmp_path, "tiled")
    for name in ("Vector", "Object Index", "Mist", "Normal", "Position"):
        np.testing.assert_allclose(tiled[name], whole[name], atol=1e-3, err_msg=name)


@pytest.mark.parametrize("world", ["city", "constant"])
def test_the_environment_pass_matches_cycles(tmp_path, world):
    """Environment: the world where camera rays see it and nothing is in front (a transparent
    film keeps it, as Cycles' does); zero on surfaces. An HDRI and a constant world."""
    from devkit.builders import set_world_color
    from devkit.world_scene import set_world_hdri

    def build(engine):
        scene = _scene(engine, "LINEAR")
        if world == "city":
            set_world_hdri(scene, "city")
        else:
            set_world_color(scene, (0.2, 0.3, 0.4))
        scene.camera.rotation_euler.x = math.radians(85)  # more sky
        scene.render.film_transparent = True
        scene.view_layers[0].use_pass_environment = True
        return scene

    lucent = render_passes(build("LUCENT"), tmp_path, "lucent")
    cycles = render_passes(setup_cycles(build("CYCLES"), samples=4), tmp_path, "cycles")
    sky = np.linalg.norm(cycles["Normal"], axis=-1) == 0.0
    assert sky.sum() > 0.2 * sky.size and (lucent["Combined"][sky][:, 3] == 0.0).all()
    env, reference = lucent["Environment"], cycles["Environment"]
    error = np.abs(env[sky] - reference[sky]).mean() / reference[sky].mean()
    print(f"environment ({world}): {100 * error:.3f} % mean")
    assert error < 0.01
    np.testing.assert_array_equal(env[~sky & (np.abs(reference).sum(axis=-1) == 0)], 0.0)


def test_the_ambient_occlusion_pass_against_cycles(tmp_path):
    """Ambient Occlusion: the world occlusion's visibility within the world's AO Distance
    (GTAO for the pass alone: the world light, and so Combined, stay unoccluded) against
    Cycles' ray-traced pass (128 samples, its noise about 0.04 a pixel)."""
    from devkit.builders import set_world_color

    def build(engine):
        scene = _scene(engine, "LINEAR")
        set_world_color(scene, (0.3, 0.3, 0.3))
        scene.world.light_settings.distance = 1.0
        scene.view_layers[0].use_pass_ambient_occlusion = True
        return scene

    scene = build("LUCENT")
    lucent = render_passes(scene, tmp_path, "lucent")
    scene.view_layers[0].use_pass_ambient_occlusion = False
    without = render_passes(scene, tmp_path, "without")
    cycles = render_passes(setup_cycles(build("CYCLES"), samples=128), tmp_path, "cycles")
    np.testing.assert_array_equal(lucent["Combined"], without["Combined"])  # only a pass
    hit = np.linalg.norm(cycles["Normal"], axis=-1) > 0.5
    ao, reference = lucent["Ambient Occlusion"][..., 0], cycles["Ambient Occlusion"][..., 0]
    error = np.abs(ao - reference)[hit]
    occluded = hit & (reference < 0.8)
    print(
        f"ambient occlusion: {error.mean():.4f} mean abs, {np.percentile(error, 95):.3f} p95; "
        f"occluded pixels {ao[occluded].mean():.3f} against {reference[occluded].mean():.3f}"
    )
    assert occluded.sum() > 50 and (ao[~hit] == 0.0).all() and ao[hit].max() <= 1.0
    assert error.mean() < 0.06


def test_the_compositor_reads_the_passes(tmp_path):
    """With Compositing on, what is saved is the compositor's output: Render Layers' Object
    Index (Lucent's, under this Blender's name) through an ID Mask is the cube's matte."""
    import bpy

    from lucent.core.passes import RENDER_PASSES

    scene = _scene("LUCENT", "LINEAR")
    tree, output = compositor_output(scene, "Matte")
    layers = tree.nodes.new("CompositorNodeRLayers")
    mask = tree.nodes.new("CompositorNodeIDMask")
    if "Index" in mask.inputs:
        mask.inputs["Index"].default_value = 7  # the cube
    else:
        mask.index = 7
    name = next(p for p in RENDER_PASSES if p.key == "object_index").blender_name(bpy.app.version)
    tree.links.new(layers.outputs[name], mask.inputs[0])
    tree.links.new(mask.outputs[0], output.inputs[0])
    scene.render.use_compositing = True
    passes = render_passes(scene, tmp_path, "passes")  # the multilayer EXR: the passes
    matte = render_composited(scene, tmp_path / "matte.exr")[..., 0]
    index = passes["Object Index"]
    assert (index == 7).sum() > 100
    assert (matte[index == 7] > 0.99).mean() > 0.95 and (matte[index == 1] < 0.01).mean() > 0.95


def _principled(name, color, metallic=0.0, emission=None):
    import bpy

    material = bpy.data.materials.new(name)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*color, 1.0)
    bsdf.inputs["Metallic"].default_value = metallic
    bsdf.inputs["Roughness"].default_value = 0.4
    if emission is not None:
        bsdf.inputs["Emission Color"].default_value = (*emission, 1.0)
        bsdf.inputs["Emission Strength"].default_value = 2.0
    return material


def test_diffuse_color_and_emission_match_cycles(tmp_path):
    """Diffuse Color (the diffuse closure's weight: a Principled base colour as its layers
    leave it, half of it at metallic 0.5, none for a metal; a Diffuse BSDF's colour),
    Emission (a Principled emission) and Diffuse Direct (the light the diffuse part reflects
    per unit of its colour; 0 for the metal), against Cycles' passes on interior pixels."""

    def build(engine):
        scene = empty_scene(96, 64, engine=engine)
        floor = add_plane(size=30.0, material=diffuse_material("Floor", (0.5, 0.6, 0.7)))
        spheres = [
            ("Dielectric", (0.8, 0.3, 0.1), 0.0, None),
            ("Half metal", (0.2, 0.7, 0.3), 0.5, None),
            ("Metal", (0.9, 0.6, 0.2), 1.0, None),
            ("Glowing", (0.3, 0.3, 0.8), 0.0, (1.0, 0.5, 0.1)),
        ]
        for k, (name, color, metallic, emission) in enumerate(spheres):
            sphere = add_sphere(
                location=(-2.4 + 1.6 * k, 0.5, 0.7),
                radius=0.7,
                material=_principled(name, color, metallic, emission),
                smooth=True,
            )
            sphere.pass_index = k + 2
        floor.pass_index = 1
        # Lucent's emitters light nothing; Cycles' light what is near unless told not to.
        sphere.active_material.cycles.emission_sampling = "NONE"
        add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3))
        add_camera(location=(0.0, -7.0, 3.5), rotation=(math.radians(68), 0.0, 0.0), lens=35.0)
        layer = scene.view_layers[0]
        layer.use_pass_diffuse_color = layer.use_pass_emit = layer.use_pass_object_index = True
        layer.use_pass_diffuse_direct = True
        scene.lucent.aa_samples = 1
        return scene

    lucent = render_passes(build("LUCENT"), tmp_path, "lucent")
    cycles = render_passes(setup_cycles(build("CYCLES"), samples=4), tmp_path, "cycles")
    index = cycles["Object Index"]
    interior = _interior(index) & (np.linalg.norm(cycles["Normal"], axis=-1) > 0.5)
    # Diffuse Direct off the shadows' edges (where the penumbrae differ: docs/SHADOWS.md).
    direct = cycles["Diffuse Direct"].mean(axis=-1)
    padded = np.pad(direct, 1, mode="edge")
    windows = [
        padded[1 + dy : 1 + dy + direct.shape[0], 1 + dx : 1 + dx + direct.shape[1]]
        for dy in (-1, 0, 1)
        for dx in (-1, 0, 1)
    ]
    smooth = np.ptp(windows, axis=0) <= 0.05 * np.maximum(direct, 1e-3)
    masks = {"Diffuse Color": interior, "Emission": interior, "Diffuse Direct": interior & smooth}
    floor = interior & (index == 1)
    assert (smooth & floor).sum() > 0.7 * floor.sum()  # most of the floor is off the edges
    for name in ("Diffuse Color", "Emission", "Diffuse Direct"):
        region = masks[name]
        got, want = lucent[name][region], cycles[name][region]
        error = np.abs(got - want).mean() / max(float(np.abs(want).mean()), 1e-6)
        per_object = {
            int(i): float(
                np.abs(
                    lucent[name][region & (index == i)] - cycles[name][region & (index == i)]
                ).mean()
            )
            for i in np.unique(index[region])
        }
        print(f"{name}: {100 * error:.3f} % mean; per object (mean abs) {per_object}")
        assert error < 0.01, name
    glowing, metal = interior & (index == 5), interior & (index == 4)
    assert lucent["Emission"][glowing].mean() > 0.5  # it glows (2 x its colour)
    assert lucent["Diffuse Color"][metal].max() == 0.0  # a metal has no diffuse part
    assert lucent["Diffuse Color"][interior & (index == 2)].mean() > 0.3


def test_the_normal_pass_follows_a_bump(tmp_path):
    """A bumped relief (the Displacement socket, method Bump): the Normal pass is the bumped
    shading normal, as Cycles' (the normal-mapped case: test_normal_maps.py)."""
    import bpy

    from devkit.comparison_scene import normal_pass_against_cycles
    from devkit.relief_scene import build

    angles, tilts, hit = normal_pass_against_cycles(
        lambda engine: build(engine, method="BUMP", size=(96, 64)), tmp_path
    )
    angle, tilt = angles[hit], tilts[hit]
    print(f"normal pass under a bump: {angle.mean():.3f} deg mean, tilt {tilt.mean():.1f} deg")
    # Measured 0.30 deg mean, 1.13 deg p95 (the bump's differences are the pixel's, as
    # Cycles', but from screen derivatives); the relief tilts the normal 17.6 deg. Blender
    # 4.2's Bump has no Filter Width (its Cycles steps a ray differential of its own;
    # docs/MATERIALS.md): 1.88 deg mean there.
    allowed = 1.0 if bpy.app.version >= (4, 5, 0) else 2.5
    assert tilt.mean() > 10.0 and hit.mean() > 0.5
    assert angle.mean() < allowed and np.percentile(angle, 95) < 3.0 * allowed


def _glossy_scene(engine):
    """Glossy lobes of each kind on spheres under a sun: a rough dielectric, a gold metal, a
    Glossy BSDF and a coated dielectric; a Diffuse BSDF floor (Glossy Color 0)."""
    import bpy

    scene = empty_scene(96, 48, engine=engine)
    floor = add_plane(size=30.0, material=diffuse_material("Floor", (0.5, 0.6, 0.7)))
    floor.pass_index = 1
    dielectric = _principled("Dielectric", (0.8, 0.3, 0.1))
    gold = _principled("Gold", (0.9, 0.6, 0.2), metallic=1.0)
    glossy = bpy.data.materials.new("Glossy")
    glossy.use_nodes = True
    tree = glossy.node_tree
    node = tree.nodes.new("ShaderNodeBsdfGlossy")
    node.inputs["Color"].default_value = (0.8, 0.5, 0.3, 1.0)
    node.inputs["Roughness"].default_value = 0.3
    tree.links.new(node.outputs[0], tree.nodes["Material Output"].inputs["Surface"])
    coated = _principled("Coated", (0.2, 0.4, 0.8))
    coated.node_tree.nodes["Principled BSDF"].inputs["Coat Weight"].default_value = 1.0
    for k, material in enumerate((dielectric, gold, glossy, coated)):
        sphere = add_sphere(
            location=(-2.4 + 1.6 * k, 0.5, 0.7), radius=0.7, material=material, smooth=True
        )
        sphere.pass_index = k + 2
    add_light("SUN", energy=2.0, rotation=(0.5, 0.2, 0.3), angle=0.0)
    add_camera(location=(0.0, -7.0, 2.0), rotation=(math.radians(80), 0.0, 0.0), lens=35.0)
    layer = scene.view_layers[0]
    layer.use_pass_glossy_color = layer.use_pass_glossy_direct = True
    layer.use_pass_object_index = True
    scene.lucent.aa_samples = 1
    return scene


def test_glossy_color_and_direct_match_cycles(tmp_path):
    """Glossy Color (each glossy lobe's closure weight times Cycles' albedo estimate of its
    Fresnel) and Glossy Direct (the glossy light over it) against Cycles' passes, per object
    on interior pixels off the highlights' steep parts; the coat is Cycles 4.5's (4.2 takes
    the smooth Fresnel of its view)."""
    import bpy

    lucent = render_passes(_glossy_scene("LUCENT"), tmp_path, "lucent")
    cycles = render_passes(setup_cycles(_glossy_scene("CYCLES"), samples=4), tmp_path, "cycles")
    index = cycles["Object Index"]
    interior = _interior(index) & (np.linalg.norm(cycles["Normal"], axis=-1) > 0.5)
    assert not lucent["Glossy Color"][interior & (index == 1)].any()  # the diffuse floor
    objects = {2: "dielectric", 3: "gold", 4: "Glossy BSDF", 5: "coated"}
    if bpy.app.version < (4, 5, 0):
        del objects[5]
    for i, name in objects.items():
        region = interior & (index == i)
        color_error = np.abs(lucent["Glossy Color"][region] - cycles["Glossy Color"][region])
        scale = cycles["Glossy Color"][region].mean()
        got = lucent["Glossy Direct"][region] * lucent["Glossy Color"][region]
        want = cycles["Glossy Direct"][region] * cycles["Glossy Color"][region]
        direct_error = np.abs(got - want).mean() / max(float(want.mean()), 1e-6)
        print(
            f"{name}: Glossy Color {100 * color_error.mean() / scale:.3f} % mean, "
            f"{100 * color_error.max() / scale:.2f} % max; glossy light "
            f"{100 * direct_error:.2f} % mean"
        )
        # Measured: Glossy Color 0.008-0.065 % mean (1.0 % at worst, the coat's rim), the
        # glossy light (Glossy Direct x Glossy Color) 0.06-0.12 % mean (the gold 0.48 %
        # against 4.2's and 4.5's Cycles).
        assert region.sum() > 30
        assert color_error.mean() < 0.002 * scale, name
        assert direct_error < 0.01, name
        direct = lucent["Glossy Direct"][region]
        assert np.isfinite(direct).all() and direct.max() > 0.0


def test_material_passes_under_an_hdri_world_are_zero_behind_the_scene(tmp_path):
    """The world's background is drawn into the colour alone: the background shader writes
    one output, and llvmpipe left NaNs and stray values in the other targets of the
    framebuffer it drew into (7 NaN pixels, Diffuse Color up to 5.99, before)."""
    from devkit.comparison_scene import LIGHT_CASES, WORLD, build_scene
    from devkit.world_scene import set_world_hdri

    scene = build_scene("LUCENT", light=LIGHT_CASES["point"][0], world=WORLD)
    set_world_hdri(scene, "forest", strength=0.5)
    layer = scene.view_layers[0]
    layer.use_pass_diffuse_color = layer.use_pass_emit = True
    scene.lucent.aa_samples = 4
    passes = render_passes(scene, tmp_path, "hdri")
    from devkit.image_masks import dilate

    sky = passes["Depth"] > 1e9
    sky &= ~dilate(~sky, 1)  # not beside the horizon (the first sample is not at the centre)
    assert sky.sum() > 20
    for name in ("Diffuse Color", "Emission"):
        assert np.isfinite(passes[name]).all()
        assert np.abs(passes[name][sky]).max() == 0.0
    assert passes["Diffuse Color"].max() <= 0.8 + 1e-6  # the scene's brightest albedo
