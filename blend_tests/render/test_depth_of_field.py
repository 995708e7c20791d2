"""Depth of field from the camera's own settings (issue 11, point 2; core/camera_lens.py):
each render sample sees the scene through another point of the lens. A tiny light out of
focus spreads over the disc Blender's circle of confusion gives, in the aperture's shape; the
spheres of devkit/dof_scene.py against Cycles' thin lens. (The viewport through the camera:
test_viewport_path.py.)"""

import math

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_sphere, empty_scene, node_material
from devkit.comparison_scene import setup_cycles
from devkit.dof_scene import build
from devkit.render_io import render_passes
from lucent.core.camera_lens import LensData, circle_of_confusion_px

LUMA = np.array([0.2126, 0.7152, 0.0722])


def _dot_scene(samples, blades=0):
    """A 2 mm emissive ball 0.5 m ahead of a camera focused at 4 m, f/1.4, 85 mm, on black."""
    width, height = 128, 128
    scene = empty_scene(width, height)
    scene.lucent.aa_samples = samples
    scene.render.filter_size = 0.0
    glow = node_material("glow")
    bsdf = glow.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    bsdf.inputs["Emission Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    bsdf.inputs["Emission Strength"].default_value = 2000.0
    add_sphere(radius=0.001, location=(0.0, 0.0, -0.5), material=glow, smooth=True)
    camera = add_camera(location=(0.0, 0.0, 0.0), lens=85.0)
    camera.data.dof.use_dof = True
    camera.data.dof.focus_distance = 4.0
    camera.data.dof.aperture_fstop = 1.4
    camera.data.dof.aperture_blades = blades
    return scene, camera


def test_an_out_of_focus_point_spreads_over_blenders_circle_of_confusion(tmp_path):
    """The ball's light (its own image is 1.2 px across) covers a disc whose radius, from its
    second moment (R^2 / 2 for a uniform disc), is R |1/z - 1/d| f_px with R = lens / (2
    f-stop): 16.1 px here; measured 16.1 px. The light's total is kept."""
    scene, camera = _dot_scene(256)
    image = render_passes(scene, tmp_path, "dot")["Combined"][..., :3] @ LUMA
    bpy.context.view_layer.update()
    projection = np.array(
        camera.calc_matrix_camera(bpy.context.evaluated_depsgraph_get(), x=128, y=128)
    )
    lens = LensData(aperture_radius=85e-3 / (2 * 1.4), focus_distance=4.0)
    expected = float(circle_of_confusion_px(lens, 0.5, projection, 128))
    y, x = np.mgrid[0:128, 0:128] + 0.5
    total = image.sum()
    cx, cy = (image * x).sum() / total, (image * y).sum() / total
    radius = math.sqrt(2.0 * (image * ((x - cx) ** 2 + (y - cy) ** 2)).sum() / total)
    ball_px = 0.001 / 0.5 * 0.5 * 128 * projection[0, 0]  # the ball's radius on the screen
    print(f"CoC radius {radius:.2f} px, Blender's {expected:.2f} px")
    assert expected > 10.0
    assert abs(radius - expected) < 0.02 * expected
    assert abs(cx - 64.0) < 0.5 and abs(cy - 64.0) < 0.5
    # Its light is kept: the ball's disc (radiance 2000) over the screen, within 5 % (the
    # 1.2 px ball covers pixel centres by chance at each lens point: measured 3.5 %).
    np.testing.assert_allclose(total, 2000.0 * math.pi * ball_px**2, rtol=0.05)


def _reach(image, bins=40):
    """The lit region's farthest pixel from the centre in each of `bins` directions."""
    y, x = np.nonzero(image > 0.25 * np.median(image[image > 0]))
    r = np.hypot(x + 0.5 - 64.0, y + 0.5 - 64.0)
    angle = np.arctan2(y + 0.5 - 64.0, x + 0.5 - 64.0)
    directions = np.linspace(-np.pi, np.pi, bins, endpoint=False)
    return np.array(
        [r[np.abs(np.angle(np.exp(1j * (angle - a)))) < 0.08].max() for a in directions]
    )


def test_blades_shape_the_bokeh(tmp_path):
    """Five blades: the disc becomes Cycles' pentagon, reaching out to its corners in five
    directions and only to the apothem (cos 36 degrees) between them; the disc's reach is
    the same all round."""
    reach = {}
    for blades in (0, 5):
        scene, _camera = _dot_scene(256, blades=blades)
        image = render_passes(scene, tmp_path, f"blades {blades}")["Combined"][..., :3] @ LUMA
        reach[blades] = _reach(image)
    spread = {k: r.max() / r.min() for k, r in reach.items()}
    print(f"reach max / min: disc {spread[0]:.2f}, pentagon {spread[5]:.2f}")
    # Measured 1.19 (the pixels of a 16 px disc) and 1.49.
    assert spread[0] < 1.25 and spread[5] > spread[0] + 0.2


@pytest.mark.slow
def test_depth_of_field_matches_cycles(tmp_path):
    """devkit/dof_scene.py, f/1.4: Lucent's 64 jittered-aperture samples against Cycles' 512
    spp thin lens, mean |dY| / mean Y; measured 0.19 % (the pinhole: 3.73 %; EEVEE 2.77 %,
    scripts/camera_effects_report.py dof)."""
    cycles = render_passes(setup_cycles(build("CYCLES"), 512), tmp_path, "cycles")["Combined"]
    reference = cycles[..., :3] @ LUMA
    errors = {}
    for use_dof in (True, False):
        scene = build("LUCENT", use_dof=use_dof)
        scene.lucent.aa_samples = 64
        scene.render.filter_size = 0.0
        image = render_passes(scene, tmp_path, f"dof {use_dof}")["Combined"][..., :3] @ LUMA
        errors[use_dof] = float(np.abs(image - reference).mean() / reference.mean())
    print(f"depth of field {100 * errors[True]:.2f} %, pinhole {100 * errors[False]:.2f} %")
    assert errors[True] < 0.01 and errors[True] < 0.25 * errors[False]


def test_blenders_depth_of_field_panels_show_for_lucent():
    """Object Data > Depth of Field and its Aperture (Blender's own panels: every setting in
    them is read), with Lucent's note on how the lens is sampled."""
    from types import SimpleNamespace

    import lucent.ui as ui
    from devkit.panels import PanelRecorder

    for name in ("DATA_PT_camera_dof", "DATA_PT_camera_dof_aperture"):
        assert "LUCENT" in getattr(bpy.types, name).COMPAT_ENGINES
    scene, camera = _dot_scene(16)
    body = []
    context = SimpleNamespace(engine="LUCENT", camera=camera.data, scene=scene)
    ui._draw_dof_note(SimpleNamespace(layout=PanelRecorder(body)), context)
    viewport = scene.lucent.viewport_aa_samples
    assert body == [
        "dof_method",
        f"label:A lens point per sample (16 render, {viewport} viewport)",
    ]
    scene.lucent.dof_method = "GATHER"  # what the gather reads instead
    body.clear()
    ui._draw_dof_note(SimpleNamespace(layout=PanelRecorder(body)), context)
    assert body == ["dof_method", "dof_gather_points", "dof_max_size"]
