"""The viewport's Rendered mode draws through ViewportSession.render_view, the same renderer
as F12. No GUI Blender runs here, so a test engine calls render_view with stand-ins for the
region (width, height) and its region data (view and window matrices) and writes that frame
as its result; it must equal the F12 render of the same camera."""

from types import SimpleNamespace

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_cube, add_light, add_plane, add_sphere, diffuse_material
from devkit.render_io import render_passes
from lucent.viewport import ViewportSession


def draw_every_sample(session, depsgraph, region, region_data, redraws=None):
    """Redraw as Blender does after engine.tag_redraw until the viewport's samples are all
    drawn; `redraws`: a list the redraws' frames are appended to."""
    while True:
        frame = session.render_view(depsgraph, region, region_data)
        if redraws is not None:
            redraws.append(frame)
        if frame.finished:
            return frame


class ViewportStandInEngine(bpy.types.RenderEngine):
    # Not a subclass of LucentRenderEngine: registering a subclass of a registered engine
    # breaks Blender's lookup of the parent's Python class (and crashed the next render).
    bl_idname = "LUCENT_VIEWPORT_TEST"
    bl_label = "Lucent viewport path (test)"
    bl_use_gpu_context = True
    view_perspective = "CAMERA"  # looking through the scene's camera, or "PERSP"

    def render(self, depsgraph):
        scene = depsgraph.scene
        width, height = self.resolution_x, self.resolution_y
        camera = scene.camera.evaluated_get(depsgraph)
        region = SimpleNamespace(width=width, height=height)
        region_data = SimpleNamespace(
            view_matrix=camera.matrix_world.normalized().inverted(),
            window_matrix=camera.calc_matrix_camera(depsgraph, x=width, y=height),
            view_perspective=ViewportStandInEngine.view_perspective,
        )
        session = ViewportSession()
        session.update(depsgraph)
        pixels = draw_every_sample(session, depsgraph, region, region_data).read_color()
        result = self.begin_result(0, 0, width, height)
        result.layers[0].passes["Combined"].rect.foreach_set(pixels.ravel())
        self.end_result(result)
        session.free()


@pytest.fixture
def viewport_engine():
    bpy.utils.register_class(ViewportStandInEngine)
    yield ViewportStandInEngine.bl_idname
    bpy.utils.unregister_class(ViewportStandInEngine)


def test_viewport_path_renders_what_f12_renders(scene, tmp_path, viewport_engine):
    add_plane(size=6.0, material=diffuse_material())
    add_sphere(location=(0, 0, 1), material=diffuse_material("Red", (0.8, 0.2, 0.1)), smooth=True)
    add_cube(location=(1.6, 0.5, 0.5), material=diffuse_material("Blue", (0.1, 0.2, 0.8)))
    add_light("SPOT", energy=400, location=(2, -2, 4), rotation=(0.6, 0, 0.8), spot_blend=0.4)
    add_light("POINT", energy=200, location=(-2, -1, 2))
    add_camera(location=(0, -6, 3), rotation=(1.15, 0, 0))
    scene.render.resolution_x, scene.render.resolution_y = 96, 64
    scene.lucent.aa_samples = scene.lucent.viewport_aa_samples = 4
    f12 = render_passes(scene, tmp_path, "f12")["Combined"]
    scene.render.engine = viewport_engine
    viewport = render_passes(scene, tmp_path, "viewport")["Combined"]
    assert f12[..., 3].min() == 1.0 and f12[..., 0].std() > 0.01  # a real, varied image
    np.testing.assert_allclose(viewport, f12, rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("perspective", ["CAMERA", "PERSP"])
def test_the_viewport_has_the_cameras_depth_of_field_through_it(
    tmp_path, viewport_engine, perspective
):
    """Through the camera the viewport draws its depth of field as F12 does; in a free view
    (the same matrices, not the camera's view) a pinhole, as EEVEE's viewport."""
    from devkit.dof_scene import build

    scene = build("LUCENT", size=(64, 40))
    scene.lucent.aa_samples = scene.lucent.viewport_aa_samples = 8
    f12 = render_passes(scene, tmp_path, "f12")["Combined"]
    scene.camera.data.dof.use_dof = False
    pinhole = render_passes(scene, tmp_path, "pinhole")["Combined"]
    scene.camera.data.dof.use_dof = True
    scene.render.engine = viewport_engine
    ViewportStandInEngine.view_perspective = perspective
    try:
        viewport = render_passes(scene, tmp_path, "viewport")["Combined"]
    finally:
        ViewportStandInEngine.view_perspective = "CAMERA"
    assert np.abs(f12 - pinhole).max() > 0.05  # the blur shows
    expected = f12 if perspective == "CAMERA" else pinhole
    np.testing.assert_allclose(viewport, expected, rtol=1e-5, atol=1e-6)


def test_the_viewport_draws_the_post_effects_as_f12(tmp_path, viewport_engine):
    """Bloom, auto exposure and a grade: the viewport's frame is F12's (issue 11, point 6)."""
    from devkit.post_scene import build

    scene = build()
    scene.lucent.aa_samples = scene.lucent.viewport_aa_samples = 2
    scene.lucent.bloom = scene.lucent.auto_exposure = True
    scene.lucent.color_grade = "SEPIA"
    f12 = render_passes(scene, tmp_path, "f12")["Combined"]
    scene.render.engine = viewport_engine
    viewport = render_passes(scene, tmp_path, "viewport")["Combined"]
    np.testing.assert_allclose(viewport, f12, rtol=1e-5, atol=1e-6)
