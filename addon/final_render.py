"""F12, `blender -b … -f` and bpy renders: snapshot, render, write the passes."""

import time
from dataclasses import replace

import numpy as np

from .core.motion_blur import MotionStep, frame_and_subframe, motion_steps, shutter_interval
from .core.post.post_options import (
    lut_message,
    motion_velocity,
    post_enabled,
    reconstructs_motion,
)
from .core.renderer import Renderer
from .snapshot import SnapshotBuilder
from .snapshot.builder import instance_matrices, render_settings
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
    settings = render_settings(scene, view_layer)
    steps, warnings = frame_motion_steps(scene, settings.aa_samples)
    if reconstructs_motion(scene.render, scene.lucent):
        settings = replace(
            settings, motion_velocity=shutter_motion(engine, depsgraph, width, height, rect)
        )
    if scene.lucent.color_grade == "LUT" and settings.color_grade != "LUT":
        warnings.append("Color Grade LUT: " + lut_message(scene.lucent.color_grade_lut))
    if len(steps) > 1 and settings.outline is not None:
        warnings.append("outlines are not drawn with motion blur (they need one instant)")
    for warning in warnings:
        engine.report({"WARNING"}, f"Lucent: {warning}")
    frame = scene.frame_current
    color = depth = output = merged = None
    snapshot_ms = readback_ms = 0.0
    reported = set()
    depth_step = min(range(len(steps)), key=lambda i: abs(steps[i].offset))  # nearest the frame
    total_samples = sum(s.samples for s in steps)
    # A frame drawn in steps post-processes their sum once (bloom of the blurred frame).
    post_after_steps = len(steps) > 1 and post_enabled(settings)
    step_settings = (
        replace(settings, bloom=None, auto_exposure=None, color_grade="NONE", outline=None)
        if post_after_steps
        else settings
    )
    engine.update_stats("", "Lucent | rendering")
    try:
        for k, step in enumerate(steps):
            if len(steps) > 1:  # the scene at this step's time (Cycles' motion sync does so)
                engine.frame_set(*frame_and_subframe(frame, step.offset))
            camera_object = scene.camera.evaluated_get(depsgraph) if scene.camera else None
            camera = camera_from_object(depsgraph, camera_object, width, height, rect)
            t = time.perf_counter()
            snapshot = SnapshotBuilder().build(depsgraph)
            snapshot_ms += 1000.0 * (time.perf_counter() - t)
            for warning in snapshot.warnings:
                if warning not in reported:
                    reported.add(warning)
                    engine.report({"WARNING"}, f"Lucent: {warning}")
            renderer = final_renderer()
            # Mesh keys hold evaluated-data pointers, valid within one depsgraph evaluation
            # only: a later one may reuse an address for other geometry, so each upload is
            # afresh (shaders stay; shadow maps compare geometry by checksum).
            renderer.meshes.clear()
            output = renderer.render(
                snapshot,
                camera,
                replace(
                    step_settings,
                    aa_samples=step.samples,
                    sample_base=sum(s.samples for s in steps[:k]),
                    sample_total=total_samples,
                ),
                progress=lambda f, k=k: engine.update_progress((k + f) / len(steps)),
                should_stop=engine.test_break,
                sync=stats_path() is not None,
            )
            if output.cancelled:
                return
            merged = _merge_step_stats(merged, output.stats)
            t = time.perf_counter()
            step_color = output.read_color().astype(np.float64)
            color = step.weight * step_color if color is None else color + step.weight * step_color
            if settings.use_depth_pass and k == depth_step:
                depth = output.read_depth()
            readback_ms += 1000.0 * (time.perf_counter() - t)
    finally:
        if len(steps) > 1:
            engine.frame_set(frame, 0.0)  # the user's scene as it was
    for warning in output.plan.warnings:
        engine.report({"WARNING"}, f"Lucent: {warning}")
    if post_after_steps:
        color, post_timings, exposure_ev = final_renderer().post_process(
            color.astype(np.float32), settings, sync=stats_path() is not None
        )
        merged["passes"] += post_timings
        merged["exposure_ev"] = exposure_ev
    color = color.astype(np.float32)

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

    stats = merged
    stats["passes"] = [
        {"name": "snapshot", "ms": snapshot_ms},
        *stats["passes"],
        {"name": "readback", "ms": readback_ms},
        {"name": "write_result", "ms": write_ms},
    ]
    stats["total_ms"] = 1000.0 * (time.perf_counter() - start)
    stats["frame"] = frame
    stats["motion_steps"] = len(steps)  # 1: no motion blur
    stats["depth_of_field"] = camera.lens is not None
    stats["plan"] = output.graph.describe()
    engine.update_stats("", f"Lucent | {stats['plan']} | {stats['total_ms']:.0f} ms")
    append_stats(stats)


def _merge_step_stats(merged, stats):
    """One frame's stats from its motion steps': the passes of every step in order, the
    counts summed (a frame without motion blur: its one render's)."""
    if merged is None:
        return dict(stats, passes=list(stats["passes"]))
    merged["passes"] += stats["passes"]
    for key in ("samples", "draw_calls", "triangles", "shader_variants_compiled", "world_bake_ms"):
        merged[key] += stats[key]
    return merged


def shutter_motion(engine, depsgraph, width, height, rect):
    """Where each object and the camera are at the shutter's opening and closing (the scene
    evaluated at those times, matrices only), for motion blur by reconstruction; the frame is
    put back afterwards."""
    scene = depsgraph.scene
    render, frame = scene.render, scene.frame_current
    seen = []
    try:
        for offset in shutter_interval(render.motion_blur_shutter, render.motion_blur_position):
            engine.frame_set(*frame_and_subframe(frame, offset))
            camera_object = scene.camera.evaluated_get(depsgraph) if scene.camera else None
            camera = camera_from_object(depsgraph, camera_object, width, height, rect)
            view_projection = np.asarray(camera.projection_matrix) @ camera.view_matrix
            seen.append((instance_matrices(depsgraph), view_projection))
    finally:
        engine.frame_set(frame, 0.0)
    (opened, vp_open), (closed, vp_close) = seen
    instances = {key: (m, closed.get(key, m)) for key, m in opened.items()}
    return motion_velocity(scene.lucent, instances, vp_open, vp_close)


def frame_motion_steps(scene, samples: int):
    """(the frame's MotionSteps, warnings): one step at the frame without Motion Blur or
    with it reconstructed."""
    render = scene.render
    if (
        not render.use_motion_blur
        or render.motion_blur_shutter <= 0.0
        or reconstructs_motion(render, scene.lucent)
    ):
        return [MotionStep(0.0, max(int(samples), 1), 1.0)], []
    curve_mapping = render.motion_blur_shutter_curve
    curve_mapping.initialize()
    curve = curve_mapping.curves[0]
    steps = motion_steps(
        samples,
        render.motion_blur_shutter,
        render.motion_blur_position,
        scene.lucent.motion_blur_steps,
        curve=lambda x: curve_mapping.evaluate(curve, x),
    )
    warnings = []
    if len(steps) < 4:
        warnings.append(
            f"motion blur over {len(steps)} time step(s): raise Render Samples for a smoother "
            "blur (each step takes its share of them)"
        )
    return steps, warnings
