"""Material > Settings > Surface Mapping beyond the search itself (issue 10, point 3), on a
ramp whose height is known everywhere: the displaced point's depth written (Blender 4.5+),
emboss bump mapping against its float64 twin and the bump it approximates, Clip to UV Bounds
dropping the rays that leave the uv square."""

import math

import bpy
import gpu
import numpy as np
import pytest

from devkit.builders import add_camera, add_light, add_plane, empty_scene, math_node, node_material
from devkit.render_io import render_passes
from lucent.reference.parallax import emboss_diffuse_scale

SIZE = (64, 64)
SLOPE = 0.05  # the ramp: height 0.05 x over the 2 m plane (Height 0.5 + 0.5 x, Scale 0.1)


def _ramp_material(name, mapping, method="DISPLACEMENT"):
    """A plane's material whose Displacement is the ramp SLOPE x, drawn by `mapping`."""
    mat = node_material(name)
    tree = mat.node_tree
    nodes, links = tree.nodes, tree.links
    split = nodes.new("ShaderNodeSeparateXYZ")
    links.new(nodes.new("ShaderNodeTexCoord").outputs["Object"], split.inputs[0])
    displacement = nodes.new("ShaderNodeDisplacement")
    displacement.inputs["Midlevel"].default_value = 0.5
    displacement.inputs["Scale"].default_value = 2.0 * SLOPE
    links.new(
        math_node(tree, "ADD", math_node(tree, "MULTIPLY", split.outputs["X"], 0.5), 0.5),
        displacement.inputs["Height"],
    )
    links.new(displacement.outputs[0], nodes["Material Output"].inputs["Displacement"])
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.8, 0.8, 0.8, 1.0)
    bsdf.inputs["Specular IOR Level"].default_value = 0.0  # the diffuse alone
    mat.displacement_method = method
    mat.lucent.surface_mapping = mapping
    return mat


def _ramp_scene(mapping, sun=True):
    scene = empty_scene(*SIZE)
    scene.lucent.aa_samples = 1
    add_plane(size=2.0, material=_ramp_material(f"ramp {mapping}", mapping))
    if sun:
        add_light("SUN", energy=2.0, rotation=(math.radians(50), 0.0, math.radians(-60)), angle=0.0)
    add_camera(location=(0.0, 0.0, 3.0), ortho_scale=1.6)  # straight down, inside the plane
    return scene


def test_the_displaced_points_depth_is_written(tmp_path):
    """Seen straight down, a red quad at z = 0.02 over the ramp 0.05 x: the relief hides it
    where it rises past it (x > 0.4) once parallax mapping writes the displaced depth (a
    shader's depth write: Blender 4.5+); without, the quad covers the whole mesh."""
    scene = _ramp_scene("POM", sun=False)
    quad = node_material("red quad")
    bsdf = quad.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    bsdf.inputs["Emission Color"].default_value = (1.0, 0.0, 0.0, 1.0)
    bsdf.inputs["Emission Strength"].default_value = 1.0
    add_plane(size=2.0, name="Quad", material=quad, location=(0.0, 0.0, 0.02))
    red = render_passes(scene, tmp_path, "depth")["Combined"][..., 0]
    x = (np.arange(SIZE[0]) + 0.5) / SIZE[0] * 1.6 - 0.8  # each column's x, ortho 1.6 m
    covered = red.mean(axis=0)
    if hasattr(gpu.types.GPUShaderCreateInfo(), "depth_write"):
        edge = 0.02 / SLOPE
        assert np.all(covered[x < edge - 0.03] > 0.99) and np.all(covered[x > edge + 0.03] < 0.01)
    else:  # Blender 4.2: no depth write from a shader (docs/SURFACE_DETAIL.md)
        assert np.all(covered > 0.99)


def test_emboss_lights_the_diffuse_by_the_heights_slope(tmp_path):
    """Emboss (thesis 7.1.1) on the ramp under a sun: the diffuse is scaled by its twin's
    (N.L + (h - h shifted towards the light) / d) / N.L, exact for a ramp, within 1e-3; that
    is the bump's N.L to first order (within 0.5 %); the surface itself stays."""
    none = render_passes(_ramp_scene("NONE"), tmp_path, "none")["Combined"][..., 0]
    emboss = render_passes(_ramp_scene("EMBOSS"), tmp_path, "emboss")["Combined"][..., 0]
    bump = render_passes(_ramp_scene("BUMP"), tmp_path, "bump")["Combined"][..., 0]
    sun = next(o for o in bpy.context.scene.objects if o.type == "LIGHT")
    bpy.context.view_layer.update()
    L = np.array(sun.matrix_world.to_3x3()) @ np.array((0.0, 0.0, 1.0))  # towards the sun
    d = 1.0  # any length: the ramp's difference is linear in it
    expected = float(emboss_diffuse_scale(L[2], 0.0, SLOPE * d * L[0], d))
    ratio = emboss / none
    print(
        f"emboss / none: {ratio.mean():.5f} (twin {expected:.5f}); bump {np.mean(bump / none):.5f}"
    )
    assert abs(expected - 1.0) > 0.03  # the slope really changes the light
    np.testing.assert_allclose(ratio, expected, rtol=1e-3)
    np.testing.assert_allclose(ratio, bump / none, rtol=5e-3)


def test_emboss_with_vertex_diffuse_is_drawn_as_a_bump():
    """Emboss lights the diffuse per pixel: a Gouraud material says so and is bumped."""
    from lucent.snapshot import SnapshotBuilder

    scene = _ramp_scene("EMBOSS")
    material = scene.objects["Plane"].data.materials[0]
    material.lucent.shading_method = "GOURAUD"
    snapshot = SnapshotBuilder().build(bpy.context.evaluated_depsgraph_get())
    data = next(m for m in snapshot.materials.values() if m.bump_graph is not None)
    assert data.bump_graph is not None and data.parallax == ()
    assert any("Emboss lights the diffuse per pixel" in w for w in snapshot.warnings)


@pytest.mark.slow
def test_clip_to_uv_bounds_gives_the_relief_a_silhouette(tmp_path):
    """The relief scene's plane seen over its far edge: with Clip to UV Bounds the rays that
    leave the uv square are dropped, as Cycles' displaced grid ends there; closer to
    Cycles' coverage (alpha) than the straight edge of the mesh."""
    from devkit.comparison_scene import setup_cycles
    from devkit.relief_scene import build

    cycles_scene = setup_cycles(build("CYCLES"), 16)
    cycles_scene.render.film_transparent = True
    cycles = render_passes(cycles_scene, tmp_path, "cycles")["Combined"]
    alpha = {}
    for clip in (False, True):
        scene = build("LUCENT")
        scene.lucent.aa_samples = 4
        scene.render.filter_size = 0.0
        scene.render.film_transparent = True
        scene.objects["Plane"].data.materials[0].lucent.parallax_clip_uv = clip
        alpha[clip] = render_passes(scene, tmp_path, f"clip {clip}")["Combined"][..., 3]
    errors = {k: float(np.abs(a - cycles[..., 3]).mean()) for k, a in alpha.items()}
    print(f"coverage error: straight edge {errors[False]:.4f}, clipped {errors[True]:.4f}")
    assert alpha[True].sum() < alpha[False].sum()
    assert errors[True] < 0.8 * errors[False]


@pytest.mark.parametrize(
    ("mapping", "method", "shown"),
    [
        ("AUTO", "BUMP", []),
        ("BUMP", "DISPLACEMENT", []),
        ("EMBOSS", "DISPLACEMENT", []),
        (
            "PARALLAX",
            "DISPLACEMENT",
            ["parallax_self_shadows", "parallax_shadow_steps", "parallax_clip_uv"],
        ),
        (
            "AUTO",
            "DISPLACEMENT",
            [
                "parallax_min_steps",
                "parallax_max_steps",
                "parallax_refinement",
                "parallax_self_shadows",
                "parallax_shadow_steps",
                "parallax_clip_uv",
            ],
        ),
    ],
)
def test_material_settings_show_what_the_mapping_reads(mapping, method, shown):
    """Material > Settings draws the parallax settings the chosen mapping reads, and no
    other (Auto on a displacement is Parallax Occlusion)."""
    from types import SimpleNamespace

    import lucent.ui as ui
    from devkit.panels import PanelRecorder

    material = _ramp_material(f"panel {mapping} {method}", mapping, method)
    body = []
    ui.LUCENT_PT_material_settings.draw(
        SimpleNamespace(layout=PanelRecorder(body)), SimpleNamespace(material=material)
    )
    drawn = [k for k in body if k.startswith("parallax_")]
    assert drawn == shown
    assert "surface_mapping" in body and "displacement_method" in body
