"""The viewport's Rendered mode: the same renderer as F12, drawn through Blender's display
transform, one AA sample a redraw until the viewport's count (viewport_progress.py).
Everything but the final blit is in `render_view`, which tests call with a stand-in region
(width, height) and region data (view_matrix, window_matrix)."""

import weakref
from dataclasses import dataclass, field, replace

import gpu
from gpu_extras.presets import draw_texture_2d

from .core.gpu.readback import read_texture
from .core.post.post_options import reconstructs_motion
from .core.renderer import Renderer
from .snapshot import SnapshotBuilder
from .snapshot.builder import render_settings
from .snapshot.camera import camera_from_view, camera_lens
from .viewport_motion import adapting, extrapolated_motion, moment_of
from .viewport_progress import (
    ProgressiveSamples,
    preview_settings,
    progressive_allowed,
    view_key,
)

# Every live session, so unregister (at exit: before Blender shuts the GPU down) can free
# their GPU objects; a session dropped earlier frees them through garbage collection.
_sessions = weakref.WeakSet()


def free_viewport_sessions():
    for session in list(_sessions):
        session.free()


@dataclass
class ViewportFrame:
    """A redraw's result: its scene-linear colour and stats; `finished` False: the viewport's
    samples are not all in it yet, so another redraw should follow (engine.tag_redraw)."""

    color_texture: object
    stats: dict = field(default_factory=dict)
    finished: bool = True

    def read_color(self):
        return read_texture(self.color_texture, 4)


class ViewportSession:
    def __init__(self):
        _sessions.add(self)
        self.builder = SnapshotBuilder()
        self.renderer = Renderer()
        self.progress = ProgressiveSamples(self.renderer)
        self.snapshot = None
        self.settings = None
        self._changes = 0  # depsgraph updates seen: a change restarts the samples
        self._moment = None  # the last redraw's (viewport_motion.py)
        self._exposure_ev = None  # the last redraw's auto exposure

    def update(self, depsgraph):
        for update in depsgraph.updates:
            if update.is_updated_geometry:
                self.builder.geometry_changed(getattr(update.id.original, "name_full", ""))
        self.snapshot = self.builder.build(depsgraph)
        self.settings = render_settings(depsgraph.scene, depsgraph.view_layer_eval, viewport=True)
        self.changed()

    def changed(self):
        """What the frame is drawn from changed: the next redraw starts its samples again."""
        self._changes += 1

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
        if progressive_allowed(settings, camera, carried):
            return self._next_sample(camera, settings)
        self.progress.restart(None, 0)
        output = self.renderer.render(self.snapshot, camera, settings)
        self._exposure_ev = output.stats["exposure_ev"]
        return ViewportFrame(output.color_texture, output.stats)

    def _next_sample(self, camera, settings) -> ViewportFrame:
        """This redraw's sample added to the view's sum; a finished sum is shown again."""
        progress = self.progress
        key = (self._changes, view_key(camera))
        if key != progress.key:
            progress.restart(key, settings.aa_samples)
        elif progress.finished:
            return progress.shown
        if progress.wants_preview:  # shown, not summed: the finished frame stays F12's
            progress.previewed = True
            part = progress.next_settings(preview_settings(settings))
            output = self.renderer.render(self.snapshot, camera, part)
            texture, post_timings, _exposure = progress.with_post(output.color_texture, settings)
            stats = dict(output.stats, passes=[*output.stats["passes"], *post_timings])
            stats["progressive"] = {"samples": 0, "of": progress.total}
            return ViewportFrame(texture, stats, finished=False)
        output = self.renderer.render(self.snapshot, camera, progress.next_settings(settings))
        progress.add(output.color_texture, output.graph.samples, finished=not output.plan.draws)
        texture, post_timings, _exposure = progress.mean(settings)
        stats = dict(output.stats, passes=[*output.stats["passes"], *post_timings])
        stats["progressive"] = {"samples": progress.done, "of": progress.total}
        frame = ViewportFrame(texture, stats, finished=progress.finished)
        if frame.finished:
            progress.shown = frame
        return frame

    def free(self):
        self.progress.free()
        self.renderer.free()


def blit(engine, scene, texture):
    """Draw the scene-linear frame with Blender's colour management (the display shader)."""
    gpu.state.blend_set("ALPHA_PREMULT")
    engine.bind_display_space_shader(scene)
    draw_texture_2d(texture, (0, 0), texture.width, texture.height)
    engine.unbind_display_space_shader()
    gpu.state.blend_set("NONE")
