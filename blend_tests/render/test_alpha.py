"""Principled Alpha as Cycles composites it (a transparent closure of weight 1 - alpha): an
8-bit texture's Alpha on a plane over an opaque one, under a sun that casts no shadow, with
the material's Render Method Dithered (hashed, stratified over the AA samples) and Blended
(sorted, blended), against Cycles (max bounces 0). And the depth passes drop what hashed
alpha drops; a blended surface writes no depth."""

import bpy
import numpy as np
import pytest

from devkit.builders import (
    add_camera,
    add_cube,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
    node_material,
)
from devkit.comparison_scene import setup_cycles
from devkit.panels import PanelRecorder
from devkit.render_io import render_passes

SIZE = (48, 48)
LUCENT_SAMPLES = 32
CYCLES_SAMPLES = 256


def _alpha_image():
    image = bpy.data.images.new("AlphaTex", 4, 4, alpha=True)
    rng = np.random.default_rng(41)
    pixels = np.ones((4, 4, 4))
    pixels[..., :3] = rng.uniform(0.2, 0.9, (4, 4, 3))
    pixels[..., 3] = rng.uniform(0.1, 0.9, (4, 4))
    image.pixels.foreach_set(pixels.astype(np.float32).ravel())
    return image


def _veil(method, overlap=True, mix_shader=False):
    """The Principled BSDF with an image's Alpha; or (`mix_shader`) mixed by the image's Alpha
    with a Transparent BSDF (the Transparent BSDF first, so Fac is the coverage)."""
    mat = node_material(f"Veil {method}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    image = nodes.new("ShaderNodeTexImage")
    image.image = _alpha_image()
    links.new(image.outputs["Color"], bsdf.inputs["Base Color"])
    if mix_shader:
        mix, transparent = nodes.new("ShaderNodeMixShader"), nodes.new("ShaderNodeBsdfTransparent")
        links.new(image.outputs["Alpha"], mix.inputs["Fac"])
        links.new(transparent.outputs[0], mix.inputs[1])
        links.new(bsdf.outputs[0], mix.inputs[2])
        links.new(mix.outputs[0], nodes["Material Output"].inputs["Surface"])
    else:
        links.new(image.outputs["Alpha"], bsdf.inputs["Alpha"])
    mat.surface_render_method = method
    mat.use_transparency_overlap = overlap
    return mat


def _build(engine, method, shadow=False, planar=False, volume=False):
    scene = empty_scene(*SIZE, engine=engine)
    ground = add_plane(size=3.0, material=diffuse_material("Ground", (0.1, 0.5, 0.9)))
    if planar:  # Lucent's planar shadows onto the ground (thesis 7.2.1)
        scene.lucent.shadow_method = "PLANAR"
        ground.lucent.shadow_receiver = True
    veil = _veil(method.removesuffix(" MIX"), mix_shader=method.endswith(" MIX"))
    if volume:  # shadow volumes, and a closed caster: a flat box of the veil's material
        scene.lucent.shadow_method = "VOLUME"
        add_cube(size=1.0, location=(0.0, 0.0, 0.5), scale=(1.6, 1.6, 0.02), material=veil)
    else:
        add_plane(size=1.6, location=(0.0, 0.0, 0.5), material=veil)
    sun = add_light("SUN", energy=2.0, rotation=(0.4, 0.2, 0.0), angle=0.0)
    sun.data.use_shadow = shadow
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    return scene


def _render(tmp_path, method, shadow=False, planar=False, volume=False):
    cycles = setup_cycles(_build("CYCLES", method, shadow, volume=volume), CYCLES_SAMPLES)
    reference = render_passes(cycles, tmp_path, "cycles")["Combined"][..., :3]
    scene = _build("LUCENT", method, shadow, planar, volume)
    scene.lucent.aa_samples = LUCENT_SAMPLES
    scene.render.filter_size = 0.01  # pixel centres, as Cycles' 0.01 px Gaussian above
    scene.view_layers[0].use_pass_z = True
    passes = render_passes(scene, tmp_path, "lucent")
    return reference, passes


def _veil_pixels():
    """Pixels well inside the 1.6 m veil (it covers 0.8 of the 2 m view): not its border."""
    y, x = np.mgrid[0 : SIZE[1], 0 : SIZE[0]]
    centre = (np.array(SIZE) - 1) / 2
    half = 0.8 * SIZE[0] / 2 - 2
    return (np.abs(x - centre[0]) < half) & (np.abs(y - centre[1]) < half)


@pytest.mark.parametrize("method", ["DITHERED", "BLENDED", "DITHERED MIX"])
def test_alpha_composites_as_in_cycles(tmp_path, method):
    reference, passes = _render(tmp_path, method)
    lucent = passes["Combined"][..., :3]
    inside = _veil_pixels()
    err = np.abs(lucent[inside] - reference[inside]) / reference[inside].mean()
    bias = abs(lucent[inside].mean() - reference[inside].mean()) / reference[inside].mean()
    print(f"alpha {method} vs Cycles: mean {100 * err.mean():.3f} %, bias {100 * bias:.3f} %")
    # Hashed: 32 stratified samples leave at most 1/32 of the contrast per pixel; Cycles'
    # 256 stochastic ones about 3 % (binomial). With alpha ignored: over 40 %.
    assert err.mean() < (0.03 if method.startswith("DITHERED") else 0.02) and bias < 0.01
    depth = passes["Depth"]
    z = (depth if depth.ndim == 2 else depth[..., 0])[inside]
    if method == "BLENDED":
        assert np.allclose(z, 5.0, atol=1e-3)  # the ground: a blended veil writes no depth
    else:
        assert np.isin(np.round(z, 3), (4.5, 5.0)).all()  # the veil where kept, else the ground
        assert 0.1 < np.mean(np.isclose(z, 4.5, atol=1e-3)) < 0.9


@pytest.mark.slow
@pytest.mark.parametrize("planar", [False, True])
def test_transparent_shadows_match_cycles(tmp_path, planar):
    """The veil's shadow on the ground lets 1 - alpha of the sun through, as in Cycles: the
    shadow map holds a dithered fraction alpha of the veil's texels, which PCF averages (the
    rest is the map's edge against Cycles' exact one; opaque shadows: 28.8 %); a planar
    shadow keeps a hashed fraction alpha of the flattened veil per AA sample (opaque, as
    before: 30 % mean, 30 % bias)."""
    reference, passes = _render(tmp_path, "DITHERED", shadow=True, planar=planar)
    lucent = passes["Combined"][..., :3]
    inside = np.zeros(SIZE[::-1], bool)
    inside[2:-2, 2:-2] = True
    err = np.abs(lucent[inside] - reference[inside]) / reference[inside].mean()
    bias = abs(lucent[inside].mean() - reference[inside].mean()) / reference[inside].mean()
    label = "planar" if planar else "map"
    print(
        f"transparent {label} shadow vs Cycles: mean {100 * err.mean():.3f} %, bias {100 * bias:.3f} %"
    )
    # Measured: map 4.5 % mean, 0.06 % bias; planar 9.3 %, 0.16 % (its hard edge and two
    # hashed layers, the veil and its shadow, each stratified over the 32 samples).
    assert err.mean() < (0.12 if planar else 0.05) and bias < 0.01


def test_backface_culling_hides_the_back_of_a_surface(scene, tmp_path):
    """A plane seen from behind: drawn without the material's Backface Culling, the world's
    colour with it (as EEVEE)."""
    from devkit.builders import set_world_color

    set_world_color(scene, (0.2, 0.3, 0.4), 1.0)
    mat = diffuse_material("Culled", (0.8, 0.8, 0.8))
    plane = add_plane(size=4.0, material=mat)
    plane.rotation_euler = (3.14159265, 0.0, 0.0)  # its front faces away from the camera
    add_light("SUN", energy=2.0, rotation=(0.3, 0.0, 0.0), angle=0.0)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    seen = render_passes(scene, tmp_path, "drawn")["Combined"][..., :3]
    mat.use_backface_culling = True
    culled = render_passes(scene, tmp_path, "culled")["Combined"][..., :3]
    world = np.array([0.2, 0.3, 0.4], np.float32)
    assert np.abs(seen - world).max() > 0.1
    np.testing.assert_allclose(culled, np.broadcast_to(world, culled.shape), atol=1e-6)


def test_the_material_settings_lucent_reads_are_drawn_for_lucent():
    from types import SimpleNamespace

    import lucent.ui as ui

    panel = ui.LUCENT_PT_material_settings
    assert "LUCENT" in panel.COMPAT_ENGINES and panel.bl_context == "material"
    material = bpy.data.materials.new("Panel")
    material.surface_render_method = "BLENDED"
    drawn = []
    panel.draw(SimpleNamespace(layout=PanelRecorder(drawn)), SimpleNamespace(material=material))
    read = {"use_backface_culling", "surface_render_method", "use_transparency_overlap"}
    # Cycles' Bump Map Correction (the glossy lobes' normal), the Displacement method (a
    # Displacement output's bump) and, with a tangent-space Normal Map node, the normal map
    # method (none here).
    read |= {"use_transparent_shadow", "use_bump_map_correction", "displacement_method"}
    read |= {"surface_mapping", "cel_bands"}  # cel bands: snapshot/materials.py, NPR
    assert read == set(drawn), drawn
    material.displacement_method = "DISPLACEMENT"  # not rendered here: the panel says so
    drawn.clear()
    panel.draw(SimpleNamespace(layout=PanelRecorder(drawn)), SimpleNamespace(material=material))
    assert any(name.startswith("label:") for name in drawn), drawn


@pytest.mark.slow
def test_transparent_closed_casters_under_shadow_volumes_cast_through_the_map(tmp_path, capfd):
    """A shadow volume lets no light through, so a closed transparent caster (a flat box of
    the veil's material) casts through the dithered shadow map, with a warning. Measured
    13.6 % mean, 0.9 % bias (two dithered layers, the top and bottom faces, in PCF); drawn as
    an opaque volume, as before, 20.7 %, bias 7.7 %."""
    reference, passes = _render(tmp_path, "DITHERED", shadow=True, volume=True)
    out = capfd.readouterr()
    assert "let no light through a transparent caster" in out.out + out.err
    lucent = passes["Combined"][..., :3]
    inside = np.zeros(SIZE[::-1], bool)
    inside[2:-2, 2:-2] = True
    err = np.abs(lucent[inside] - reference[inside]) / reference[inside].mean()
    bias = abs(lucent[inside].mean() - reference[inside].mean()) / reference[inside].mean()
    print(
        f"transparent box under volumes vs Cycles: mean {100 * err.mean():.3f} %, bias {100 * bias:.3f} %"
    )
    assert err.mean() < 0.16 and bias < 0.02
