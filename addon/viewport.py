"""The viewport's Rendered mode: the same renderer as F12, drawn through Blender's display
transform. Everything but the final blit is in `render_view`, which tests call with a
stand-in region (width, height) and region data (view_matrix, window_matrix)."""

import weakref
from dataclasses import replace

import gpu
from gpu_extras.presets import draw_texture_2d

from .core.post.post_options import reconstructs_motion
from .core.renderer import Renderer
from .snapshot import SnapshotBuilder
from .snapshot.builder import render_settings
from .snapshot.camera import camera_from_view, camera_lens
from .viewport_motion import adapting, extrapolated_motion, moment_of

# Every live session, so unregister (at exit: before Blender shuts the GPU down) can free
# their GPU objects; a session dropped earlier frees them through garbage collection.
_sessions = weakref.WeakSet()


def free_viewport_sessions():
    for session in list(_sessions):
        session.free()


class ViewportSession:
    def __init__(self):
        _sessions.add(self)
        self.builder = SnapshotBuilder()
        self.renderer = Renderer()
        self.snapshot = None
        self.settings = None
        self._moment = None  # the last redraw's (viewport_motion.py)
        self._exposure_ev = None  # the last redraw's auto exposure

    def update(self, depsgraph):
        for update in depsgraph.updates:
            if update.is_updated_geometry:
                self.builder.geometry_changed(getattr(update.id.original, "name_full", ""))
        self.snapshot = self.builder.build(depsgraph)
        self.settings = render_settings(depsgraph.scene, depsgraph.view_layer_eval, viewport=True)

    def render_view(self, depsgraph, region, region_data):
        if self.snapshot is None:
            self.update(depsgraph)
        camera = camera_from_view(
            region_data.view_matrix, region_data.window_matrix, region.width, region.height
        )
        scene_camera = depsgraph.scene.camera
        if getattr(region_data, "view_perspective", "") == "CAMERA" and scene_camera is not None:
            # Through the camera: its depth of field too (as EEVEE's viewport).
            camera = replace(camera, lens=camera_lens(scene_camera.evaluated_get(depsgraph)))
        scene, settings = depsgraph.scene, self.settings
        # The redraw before is kept only for what reads it (the matrices of every instance).
        carried = settings.auto_exposure is not None or reconstructs_motion(
            scene.render, scene.lucent
        )
        moment = moment_of(scene, self.snapshot, camera) if carried else None
        if moment is not None and self._moment is not None:
            velocity = extrapolated_motion(scene, self._moment, moment)
            if velocity is not None:
                settings = replace(settings, motion_velocity=velocity)
            if settings.auto_exposure is not None and self._exposure_ev is not None:
                settings = replace(
                    settings,
                    auto_exposure=adapting(
                        scene, settings, self._moment, moment, self._exposure_ev
                    ),
                )
        self._moment = moment
        output = self.renderer.render(self.snapshot, camera, settings)
        self._exposure_ev = output.stats["exposure_ev"]
        return output

    def free(self):
        self.renderer.free()


def blit(engine, scene, texture):
    """Draw the scene-linear frame with Blender's colour management (the display shader)."""
    gpu.state.blend_set("ALPHA_PREMULT")
    engine.bind_display_space_shader(scene)
    draw_texture_2d(texture, (0, 0), texture.width, texture.height)
    engine.unbind_display_space_shader()
    gpu.state.blend_set("NONE")
