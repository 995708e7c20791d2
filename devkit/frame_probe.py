"""A frame of the current scene rendered by a Renderer inside the GPU context, its targets read
back (for the twin tests of passes that work on a whole frame: outlines, gathered depth of
field). The settings are the scene's, with `changes` (RenderSettings fields) on top."""

from dataclasses import replace

import bpy

from .gpu_probe import run_on_gpu


def render_targets(targets, size, **changes):
    """({target: (h, w, channels) array, rows bottom-up}, the camera, the stats) of one frame.
    `targets`: {name: channels}."""
    from lucent.core.gpu.readback import read_texture
    from lucent.core.renderer import Renderer
    from lucent.snapshot import SnapshotBuilder
    from lucent.snapshot.builder import render_settings
    from lucent.snapshot.camera import camera_from_object

    def job():
        depsgraph = bpy.context.evaluated_depsgraph_get()
        scene = depsgraph.scene
        camera = camera_from_object(depsgraph, scene.camera.evaluated_get(depsgraph), *size)
        settings = replace(render_settings(scene, depsgraph.view_layer_eval), **changes)
        renderer = Renderer()
        try:
            out = renderer.render(SnapshotBuilder().build(depsgraph), camera, settings)
            read = {
                name: read_texture(out.context.texture(name), channels)
                for name, channels in targets.items()
            }
            return read, camera, out.stats
        finally:
            renderer.free()

    return run_on_gpu(job)
