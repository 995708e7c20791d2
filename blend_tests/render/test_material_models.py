"""Lighting models on the Blender side: material.lucent settings, the Principled mapping, the
panel's parameters, variants, and rendered pixels for each shading method."""

import math

import bpy
import numpy as np
import pytest

from devkit.builders import (
    add_camera,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    node_material,
)
from devkit.render_io import render_passes
from lucent.snapshot.materials import extract_material
from lucent.ui import visible_material_parameters

SUN = 2.0
ALBEDO = 0.6


def _material(name="M", **settings):
    mat = diffuse_material(name, color=(ALBEDO,) * 3, principled=True)
    for key, value in settings.items():
        setattr(mat.lucent, key, value)
    return mat


def _extract(mat):
    return extract_material(mat, {}, [])


def test_script_names_and_configured_flag(scene):
    mat = _material()
    assert not mat.lucent.use_lucent_settings  # never touched
    mat.lucent.diffuse_model = "OREN_NAYAR"  # a script sets a model: the settings now apply
    assert mat.lucent.use_lucent_settings
    for prop, items in (
        ("diffuse_model", {"LAMBERT", "OREN_NAYAR", "MINNAERT"}),
        ("specular_model", {"NONE", "PHONG", "BLINN_PHONG", "SCHLICK", "WARD_ISO", "WARD_ANISO"}),
        ("shading_method", {"FLAT", "GOURAUD", "PER_PIXEL", "HYBRID"}),
    ):
        assert set(mat.lucent.bl_rna.properties[prop].enum_items.keys()) == items
    data = _extract(mat)
    assert data.diffuse_model == "OREN_NAYAR" and data.roughness == pytest.approx(0.3)


def test_panel_shows_only_the_chosen_models_parameters(scene):
    settings = _material().lucent
    settings.diffuse_model, settings.specular_model = "OREN_NAYAR", "NONE"
    shown = visible_material_parameters(settings)
    assert "roughness" in shown and "exponent" not in shown and "specular_weight" not in shown
    settings.diffuse_model, settings.specular_model = "MINNAERT", "WARD_ANISO"
    shown = visible_material_parameters(settings)
    assert {"minnaert_m", "ward_sigma_x", "ward_sigma_y", "anisotropy_direction"} <= set(shown)
    assert "roughness" not in shown and "exponent" not in shown and "ward_sigma" not in shown


def test_untouched_principled_is_shaded_as_principled(scene):
    """A material Lucent never touched is its Principled BSDF (Cycles' closure, see
    test_principled_cycles.py), read from the node's values; the thesis models apply only
    when material.lucent says so."""
    mat = node_material("P")
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.2, 0.4, 0.6, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.25
    bsdf.inputs["Metallic"].default_value = 0.5
    bsdf.inputs["Coat Weight"].default_value = 0.3
    bsdf.inputs["Emission Color"].default_value = (1.0, 0.5, 0.25, 1.0)
    bsdf.inputs["Emission Strength"].default_value = 2.0
    data = _extract(mat)
    p = data.principled
    assert p is not None and p.base_color == pytest.approx((0.2, 0.4, 0.6))
    assert (p.roughness, p.metallic, p.coat_weight) == pytest.approx((0.25, 0.5, 0.3))
    assert p.emission == pytest.approx((2.0, 1.0, 0.5))
    mat.lucent.specular_model = "PHONG"  # the user picks a thesis model
    assert _extract(mat).principled is None and _extract(mat).specular_model == "PHONG"


def _plane_render(scene, tmp_path, mat, name, samples=1):
    add_plane(size=4.0, material=mat)
    add_light("SUN", energy=SUN)
    add_camera(location=(0, 0, 5), ortho_scale=2.0)
    scene.lucent.aa_samples = samples
    return render_passes(scene, tmp_path, name)["Combined"]


def _sphere_render(scene, tmp_path, mat, name, segments=32, rings=16):
    for obj in list(bpy.data.objects):
        if obj.type == "MESH":
            bpy.data.objects.remove(obj)
    add_sphere(segments=segments, rings=rings, material=mat, smooth=True)
    if not scene.camera:
        add_light("POINT", energy=300.0, location=(2.0, -2.0, 3.0))
        add_camera(location=(0, 0, 5), lens=50.0)
        scene.render.resolution_x = scene.render.resolution_y = 96
    scene.lucent.aa_samples = 1
    return render_passes(scene, tmp_path, name)["Combined"]


@pytest.mark.parametrize(
    "settings",
    [
        dict(diffuse_model="OREN_NAYAR", roughness=0.0),
        dict(diffuse_model="MINNAERT", minnaert_m=1.0),
    ],
)
def test_limits_equal_lambert_in_renders(scene, tmp_path, settings):
    """Oren-Nayar sigma = 0 and Minnaert m = 1 render exactly what Lambert renders."""
    lambert = _sphere_render(scene, tmp_path, _material("L", diffuse_model="LAMBERT"), "lambert")
    other = _sphere_render(scene, tmp_path, _material("O", **settings), "other")
    assert lambert[..., 0].max() > 0.05
    np.testing.assert_allclose(other, lambert, rtol=1e-5, atol=1e-6)


def test_oren_nayar_flattens_the_sphere(scene, tmp_path):
    """Rough diffuse: brighter towards the terminator, relative to the lit centre."""
    lambert = _sphere_render(scene, tmp_path, _material("L"), "l")
    rough = _sphere_render(
        scene, tmp_path, _material("R", diffuse_model="OREN_NAYAR", roughness=0.6), "r"
    )
    lit = lambert[..., 0] > 0.02
    ratio_l = np.percentile(lambert[..., 0][lit], 20) / np.percentile(lambert[..., 0][lit], 95)
    ratio_r = np.percentile(rough[..., 0][lit], 20) / np.percentile(rough[..., 0][lit], 95)
    assert ratio_r > ratio_l * 1.05


def test_gouraud_equals_per_pixel_where_lighting_is_linear(scene, tmp_path):
    """A sun on a plane: the same light at every vertex, so interpolation is exact."""
    per_pixel = _plane_render(scene, tmp_path, _material("A"), "pp")
    for method in ("GOURAUD", "HYBRID", "FLAT"):
        for obj in list(bpy.data.objects):
            bpy.data.objects.remove(obj)
        other = _plane_render(scene, tmp_path, _material(method, shading_method=method), method)
        np.testing.assert_allclose(other, per_pixel, rtol=1e-5, err_msg=method)
    np.testing.assert_allclose(per_pixel[..., 0], ALBEDO * SUN / math.pi, rtol=1e-5)


def test_flat_shading_is_constant_per_triangle(scene, tmp_path):
    image = _sphere_render(
        scene, tmp_path, _material("F", shading_method="FLAT"), "flat", segments=12, rings=6
    )
    smooth = _sphere_render(scene, tmp_path, _material("S"), "smooth", segments=12, rings=6)
    covered = image[..., 3] == 1.0
    flat_colours = len(np.unique(image[covered][:, 0].round(6)))
    smooth_colours = len(np.unique(smooth[covered][:, 0].round(6)))
    assert flat_colours <= 12 * 6 and smooth_colours > 10 * flat_colours


def test_gouraud_converges_to_per_pixel_with_tessellation(scene, tmp_path):
    errors = []
    for segments, rings in ((8, 4), (64, 32)):
        per_pixel = _sphere_render(scene, tmp_path, _material("P"), f"p{segments}", segments, rings)
        gouraud = _sphere_render(
            scene,
            tmp_path,
            _material("G", shading_method="GOURAUD"),
            f"g{segments}",
            segments,
            rings,
        )
        lit = per_pixel[..., 0] > 0.05
        errors.append(np.abs(gouraud - per_pixel)[lit][:, 0].mean() / per_pixel[lit][:, 0].mean())
    assert errors[1] < 0.01 and errors[0] > 3 * errors[1]


@pytest.mark.parametrize(
    "settings, lobe",
    [
        (dict(specular_model="PHONG", exponent=80.0), 1.0),
        (dict(specular_model="BLINN_PHONG", exponent=80.0), 1.0),
        (dict(specular_model="SCHLICK", exponent=80.0), 1.0),
        (dict(specular_model="PHONG", exponent=80.0, energy_normalized=True), 82 / (2 * math.pi)),
        (
            dict(specular_model="BLINN_PHONG", exponent=80.0, energy_normalized=True),
            82 * 84 / (8 * math.pi * (2**-40 + 80)),
        ),
        (dict(specular_model="WARD_ISO", ward_sigma=0.3), 1 / (4 * math.pi * 0.09)),
        (
            dict(specular_model="WARD_ANISO", ward_sigma_x=0.2, ward_sigma_y=0.4),
            1 / (4 * math.pi * 0.08),
        ),
    ],
)
def test_specular_peak_on_a_mirror_geometry(scene, tmp_path, settings, lobe):
    """Sun and orthographic eye both along the plane's normal: R = V and H = N at every pixel,
    so each model gives its peak: out = kd albedo E / pi + ks spec_color f E."""
    ks, tint = 0.3, (1.0, 0.5, 0.25)
    mat = _material("S", specular_weight=ks, specular_color=tint, diffuse_weight=0.7, **settings)
    combined = _plane_render(scene, tmp_path, mat, "spec")
    expected = 0.7 * ALBEDO * SUN / math.pi + ks * np.array(tint) * lobe * SUN
    np.testing.assert_allclose(combined[32, 32, :3], expected, rtol=2e-5)
    np.testing.assert_allclose(combined[5, 60, :3], expected, rtol=2e-5)  # everywhere alike


def test_phong_highlight_sits_at_the_mirror_point(scene, tmp_path):
    """A point light and a perspective eye over a plane: the brightest highlight pixel is where
    the reflected ray reaches the eye, found analytically."""
    mat = _material(
        "H", specular_model="PHONG", exponent=400.0, specular_weight=1.0, diffuse_weight=0.0
    )
    add_plane(size=4.0, material=mat)
    light = (1.0, 0.0, 1.0)
    add_light("POINT", energy=500.0, location=light)
    add_camera(location=(-1.0, 0.0, 3.0), rotation=(0, 0, 0), lens=20.0)
    scene.render.resolution_x = scene.render.resolution_y = 128
    scene.lucent.aa_samples = 1
    combined = render_passes(scene, tmp_path, "mirror")["Combined"]
    row, col = np.unravel_index(np.argmax(combined[..., 0]), combined.shape[:2])
    # Mirror point on z = 0 between eye (-1, 0, 3) and light (1, 0, 1): x = -1 + 2 * 3/4.
    x_mirror = -1.0 + 2.0 * 3.0 / 4.0
    # Camera looks down -Z from x = -1: pixel column of world x, 36 mm sensor, 20 mm lens.
    half_width = 3.0 * 18.0 / 20.0
    col_expected = (x_mirror + 1.0) / half_width * 64 + 64 - 0.5
    assert abs(col - col_expected) <= 1.0 and abs(row - 63.5) <= 1.0


def test_every_model_with_every_light_type(scene, tmp_path):
    """3 diffuse x 6 specular models x 4 light types x 2 shading methods: each renders finite,
    non-negative, lit pixels (every variant compiles and reads its light)."""
    from itertools import product

    sphere_mat = _material("Any")
    add_sphere(segments=16, rings=8, material=sphere_mat, smooth=True)
    add_camera(location=(0, -4, 0), rotation=(math.pi / 2, 0, 0), lens=50.0)
    scene.render.resolution_x = scene.render.resolution_y = 24
    scene.lucent.aa_samples = 1
    lights = {
        "POINT": dict(location=(1, -3, 1)),
        "SUN": dict(rotation=(math.pi / 2 - 0.4, 0, 0.3)),
        "SPOT": dict(location=(0, -4, 0), rotation=(math.pi / 2, 0, 0)),
        "AREA": dict(location=(0.5, -3, 0.5), rotation=(math.pi / 2, 0, 0)),
    }
    diffuse = ("LAMBERT", "OREN_NAYAR", "MINNAERT")
    specular = ("NONE", "PHONG", "BLINN_PHONG", "SCHLICK", "WARD_ISO", "WARD_ANISO")
    for kind, placement in lights.items():
        light = add_light(kind, energy=200.0 if kind != "SUN" else 3.0, **placement)
        for d, s, method in product(diffuse, specular, ("PER_PIXEL", "GOURAUD")):
            sphere_mat.lucent.diffuse_model, sphere_mat.lucent.specular_model = d, s
            sphere_mat.lucent.shading_method = method
            rgb = render_passes(scene, tmp_path, "any")["Combined"][..., :3]
            assert np.isfinite(rgb).all() and (rgb >= 0).all(), (kind, d, s, method)
            assert rgb.max() > 0.01, (kind, d, s, method)
        bpy.data.objects.remove(light)


def test_per_vertex_half_vector(scene, tmp_path):
    """The thesis's interpolated H: exact where H is constant (sun, orthographic eye), and an
    approximation that differs from the exact per-pixel H under a near point light."""
    base = dict(specular_model="BLINN_PHONG", exponent=60.0, specular_weight=1.0)
    exact = _plane_render(scene, tmp_path, _material("E", **base), "exact")
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    vertex = _plane_render(
        scene, tmp_path, _material("V", per_vertex_half_vector=True, **base), "vertex"
    )
    np.testing.assert_allclose(vertex, exact, rtol=1e-5)

    for obj in list(bpy.data.objects):
        if obj.type == "LIGHT":
            bpy.data.objects.remove(obj)
    add_light("POINT", energy=100.0, location=(0.3, 0.2, 0.6))
    near_exact = _material("NE", **base)
    near_vertex = _material("NV", per_vertex_half_vector=True, **base)
    plane = next(o for o in bpy.data.objects if o.type == "MESH")
    plane.data.materials[0] = near_exact
    a = render_passes(scene, tmp_path, "near_exact")["Combined"][..., 0]
    plane.data.materials[0] = near_vertex
    b = render_passes(scene, tmp_path, "near_vertex")["Combined"][..., 0]
    assert np.isfinite(b).all() and b.max() > 0.1
    assert np.abs(a - b).max() > 0.05 * a.max()  # a 2-triangle plane: H interpolates badly
