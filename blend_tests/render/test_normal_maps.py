"""Tangent-space normal maps (thesis 7.1.3) from Blender's Normal Map node, against Cycles
with max bounces 0: a random 8-bit normal map on two planes, one with mirrored UVs (the
MikkTSpace bitangent sign), and a strength of 0.6 on a third, under a sun; Lambert materials
(Specular IOR Level 0), so only the normals differ. Includes Cycles' bump shadowing term
(Conty Estevez et al. 2019), which darkens a mapped diffuse surface by up to ~1 % here."""

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_light, add_plane, empty_scene
from devkit.comparison_scene import render_against_cycles
from devkit.normal_map_scene import (
    coat_normal_scene,
    normal_image,
    normal_mapped_material,
    vertex_space_scene,
)

SIZE = (96, 32)
# Blender 4.2's Cycles blends a normal map's Strength the older way (world space) and has the
# older bump terminator term (docs/MATERIALS.md); Lucent follows 4.5 and 5.0.
CYCLES_4_5_NORMAL_MAPS = pytest.mark.xfail(
    bpy.app.version < (4, 5, 0),
    reason="Blender 4.2's Cycles blends normal-map Strength and shadows the bump terminator "
    "the older way",
    strict=True,
)


def _scene(engine):
    scene = empty_scene(*SIZE, engine=engine)
    image = normal_image()
    for i, (strength, mirrored) in enumerate(((1.0, False), (1.0, True), (0.6, False))):
        plane = add_plane(
            size=1.8,
            material=normal_mapped_material(image, strength),
            location=(2.0 * (i - 1), 0, 0),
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
    mat = normal_mapped_material(image, strength)
    mat.name = f"NormalMapped {space} {strength}"
    mat.node_tree.nodes["Normal Map"].space = space
    return mat


def _spaces_scene(engine):
    """Object, Blender-object (y and z flipped) and world space, on planes rotated and scaled
    (the object spaces go through the normal matrix), one at strength 0.5."""
    scene = empty_scene(*SIZE, engine=engine)
    image = normal_image()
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
@CYCLES_4_5_NORMAL_MAPS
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


@pytest.mark.slow
@CYCLES_4_5_NORMAL_MAPS
def test_per_vertex_light_space_normal_mapping_against_per_pixel(tmp_path):
    """The thesis's per-vertex light-space variant differs from per pixel by the
    interpolation of the light's and view's tangent-space directions: measured against
    Cycles and against Lucent per pixel, on a sphere of 32 and 8 segments."""
    from devkit.render_io import render_passes

    errors = {}
    for segments in (32, 8):
        cycles, per_pixel, covered = render_against_cycles(
            vertex_space_scene("PER_PIXEL", segments), tmp_path
        )
        scene = vertex_space_scene("VERTEX_LIGHT_SPACE", segments)("LUCENT")
        scene.lucent.aa_samples = 1
        vertex = render_passes(scene, tmp_path, "vertex")["Combined"]
        ref = cycles[..., :3][covered]
        mean = ref.mean()
        errors[segments] = (
            np.abs(per_pixel[..., :3][covered] - ref).mean() / mean,
            np.abs(vertex[..., :3][covered] - ref).mean() / mean,
            np.abs(vertex[..., :3][covered] - per_pixel[..., :3][covered]).mean() / mean,
        )
    print(
        "per-vertex light space: "
        + "; ".join(
            f"{s} segments: per pixel vs Cycles {100 * a:.3f} %, per vertex vs Cycles "
            f"{100 * b:.3f} %, per vertex vs per pixel {100 * c:.3f} %"
            for s, (a, b, c) in errors.items()
        )
    )
    # Measured: 32 segments 0.064 / 0.77 / 0.73 %, 8 segments 0.51 / 11.8 / 11.4 %; per
    # pixel without Cycles' Bump Map Correction of the glossy normal 0.75 % and 1.30 %.
    for per_pixel_err, _vertex_err, _between in errors.values():
        assert per_pixel_err < 0.008  # per pixel: Cycles' normal map
    assert 0.002 < errors[32][2] < 0.02 and errors[32][1] < 0.02  # close on a fine mesh
    assert errors[8][2] > 5 * errors[32][2]  # coarse triangles interpolate larger turns


# A normal-mapped, coated Principled BSDF (the Coat Normal unlinked): the coat sees the smooth
# normal, the base the mapped one, as in Cycles.
_coated_scene = vertex_space_scene(
    "PER_PIXEL", 64, {"Roughness": 0.5, "Coat Weight": 1.0, "Coat Roughness": 0.15}
)


@pytest.mark.slow
@CYCLES_4_5_NORMAL_MAPS
def test_the_coat_of_a_normal_mapped_material_keeps_the_smooth_normal(tmp_path):
    """Cycles connects an unlinked Coat Normal to the smooth shading normal, not to the
    BSDF's Normal. Measured 0.035 % (with the coat on the mapped normal, as before: 9.4 %)."""
    cycles, lucent, covered = render_against_cycles(_coated_scene, tmp_path)
    ref = cycles[..., :3][covered]
    err = np.abs(lucent[..., :3][covered] - ref) / ref.mean()
    print(f"coated normal map vs Cycles: mean {100 * err.mean():.3f} %")
    assert err.mean() < 0.002


@pytest.mark.slow
# Blender 4.2's Cycles agrees where the base keeps the smooth normal (the coat's own map); the
# BSDF's mapped Normal is where its older Strength and bump terminator differ.
@pytest.mark.parametrize(
    "kind", ["MAP", "OBJECT", pytest.param("SHADING", marks=CYCLES_4_5_NORMAL_MAPS)]
)
def test_a_linked_coat_normal_matches_cycles(tmp_path, kind):
    """A Coat Normal from a Normal Map node of its own (tangent or object space, the base on
    the smooth normal) or from the one the BSDF's Normal reads: the coat lobe on that normal,
    as Cycles. Measured 0.017 / 0.024 / 0.040 %; with the coat kept on the smooth normal
    (as before) 10.0 / 12.4 / 10.1 %."""
    cycles, lucent, covered = render_against_cycles(coat_normal_scene(kind), tmp_path)
    ref = cycles[..., :3][covered]
    err = np.abs(lucent[..., :3][covered] - ref) / ref.mean()
    print(f"coat normal {kind} vs Cycles: mean {100 * err.mean():.3f} %")
    assert err.mean() < 0.003


@pytest.mark.slow
def test_environment_mapping_of_a_bumped_mirror(tmp_path):
    """Thesis 7.1.2 on a normal-mapped mirror sphere under the forest HDRI against Cycles'
    exact reflection (Glossy, roughness 0): the per-pixel form reflects about the mapped
    normal (measured 1.12 % at 96 x 96), EMBM's dU/dV offset of the smooth reflection's map
    coordinates reads far from it (126 % at the default scale 1/pi; 143 % with scale 0, the
    smooth mirror: docs/SURFACE_DETAIL.md "EMBM"); with a zero scale EMBM is exactly the smooth
    reflection; Gouraud shading, with no pixel normal, reflects nothing."""
    from devkit.comparison_scene import setup_cycles
    from devkit.embm_scene import embm_scene
    from devkit.principled_scene import index_pass, luminance, sphere_masks
    from devkit.render_io import render_passes

    cycles = render_passes(setup_cycles(embm_scene("CYCLES"), 16), tmp_path, "cycles")
    inside = sphere_masks(index_pass(cycles), 1, erode=2)[0]
    reference = luminance(cycles["Combined"])[inside]

    def lucent(environment, **kw):
        scene = embm_scene("LUCENT", environment, **kw)
        scene.lucent.aa_samples = 1
        return render_passes(scene, tmp_path, "lucent")["Combined"]

    def error(image):
        return np.abs(luminance(image)[inside] - reference).mean() / reference.mean()

    per_pixel = lucent("REFLECT")
    dudv = lucent("EMBM")
    assert error(per_pixel) <= 0.02, error(per_pixel)
    assert error(dudv) > 5 * error(per_pixel)
    smooth = lucent("REFLECT", bumped=False)
    np.testing.assert_allclose(lucent("EMBM", scale=0.0), smooth, rtol=1e-5, atol=1e-6)
    assert not np.allclose(dudv, smooth, rtol=1e-2)
    bpy.data.materials["Mirror"].lucent.shading_method = "GOURAUD"
    scene = bpy.context.scene
    scene.lucent.aa_samples = 1
    gouraud = render_passes(scene, tmp_path, "gouraud")["Combined"]
    assert luminance(gouraud)[inside].max() == 0.0


def test_the_normal_pass_follows_the_normal_map(tmp_path):
    """Cycles' Normal pass is the shading normal: after the normal map (the data pass draws a
    normal-mapped surface with its own material, draws.data_draws)."""
    from devkit.comparison_scene import normal_pass_against_cycles

    angles, tilts, hit = normal_pass_against_cycles(_scene, tmp_path)
    full_strength = hit.copy()
    full_strength[:, 2 * SIZE[0] // 3 :] = False  # the third plane's Strength 0.6 (4.2 differs)
    angle, tilt = angles[full_strength], tilts[full_strength]
    print(f"normal pass under a normal map: {angle.mean():.3f} deg mean, tilt {tilt.mean():.1f}")
    assert tilt.mean() > 5.0  # the map tilts the normals that much from the planes' (0, 0, 1)
    assert angle.mean() < 1.0 and np.percentile(angle, 95) < 3.0
