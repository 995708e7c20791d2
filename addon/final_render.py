"""F12, `blender -b … -f` and bpy renders: snapshot, render, write the passes."""

import time

import numpy as np

from .core.renderer import Renderer
from .snapshot import SnapshotBuilder
from .snapshot.builder import render_settings
from .snapshot.camera import border_rect, camera_from_object, render_size
from .stats_log import append_stats, stats_path

# Shaders and buffers live in Blender's render GPU context, which persists between renders,
# so one renderer serves every final render of the process (warm renders compile nothing).
_renderer = None


def final_renderer() -> Renderer:
    global _renderer
    if _renderer is None:
        _renderer = Renderer()
    return _renderer


def free_final_renderer():
    global _renderer
    if _renderer is not None:
        _renderer.free()
    _renderer = None


def render_frame(engine, depsgraph):
    start = time.perf_counter()
    scene = depsgraph.scene
    view_layer = depsgraph.view_layer_eval
    width, height = render_size(scene.render)
    rect = border_rect(scene.render, width, height)
    camera_object = scene.camera.evaluated_get(depsgraph) if scene.camera else None
    camera = camera_from_object(depsgraph, camera_object, width, height, rect)
    settings = render_settings(scene, view_layer)

    t = time.perf_counter()
    snapshot = SnapshotBuilder().build(depsgraph)
    snapshot_ms = 1000.0 * (time.perf_counter() - t)
    for warning in snapshot.warnings:
        engine.report({"WARNING"}, f"Lucent: {warning}")

    renderer = final_renderer()
    # Mesh keys hold evaluated-data pointers, valid within one depsgraph only: a later render
    # may reuse an address for other geometry, so final renders upload afresh (shaders stay).
    renderer.meshes.clear()  # (shadow maps are kept: they compare geometry by checksum)
    engine.update_stats("", "Lucent | rendering")
    output = renderer.render(
        snapshot,
        camera,
        settings,
        progress=engine.update_progress,
        should_stop=engine.test_break,
        sync=stats_path() is not None,
    )
    if output.cancelled:
        return
    for warning in output.plan.warnings:
        engine.report({"WARNING"}, f"Lucent: {warning}")

    t = time.perf_counter()
    color = output.read_color()
    depth = output.read_depth() if settings.use_depth_pass else None
    readback_ms = 1000.0 * (time.perf_counter() - t)

    t = time.perf_counter()
    # Blender's result is already the border rectangle: its coordinates start at the border.
    _x, _y, w, h = rect
    result = engine.begin_result(0, 0, w, h, layer=view_layer.name)
    try:
        layer = result.layers[0]
        layer.passes["Combined"].rect.foreach_set(np.ascontiguousarray(color).ravel())
        if depth is not None:
            layer.passes["Depth"].rect.foreach_set(np.ascontiguousarray(depth).ravel())
    finally:
        engine.end_result(result)
    write_ms = 1000.0 * (time.perf_counter() - t)

    stats = output.stats
    stats["passes"] = [
        {"name": "snapshot", "ms": snapshot_ms},
        *stats["passes"],
        {"name": "readback", "ms": readback_ms},
        {"name": "write_result", "ms": write_ms},
    ]
    stats["total_ms"] = 1000.0 * (time.perf_counter() - start)
    stats["frame"] = scene.frame_current
    stats["plan"] = output.graph.describe()
    engine.update_stats("", f"Lucent | {stats['plan']} | {stats['total_ms']:.0f} ms")
    append_stats(stats)
