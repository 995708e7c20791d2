"""F12, `blender -b … -f` and bpy renders: snapshot, render, write the passes."""

import time
from dataclasses import replace

import bpy
import gpu
import numpy as np

from .core.motion_blur import MotionStep, frame_and_subframe, motion_steps, shutter_interval
from .core.passes import RENDER_PASSES, data_pass_images
from .core.post.post_options import (
    MotionVelocity,
    lut_message,
    motion_velocity,
    post_enabled,
    reconstructs_motion,
    without_post,
)
from .core.renderer import Renderer
from .core.tiles import Tile, frame_tiles, needs_tiles, tile_limit, tile_margin, tiled_settings
from .snapshot import SnapshotBuilder
from .snapshot.builder import instance_matrices, render_settings
from .snapshot.camera import border_rect, camera_from_object, render_size
from .stats_log import append_stats, stats_path

# The passes' names in this Blender (engine.update_render_passes registers them so).
PASS_NAMES = {p.key: p.blender_name(bpy.app.version) for p in RENDER_PASSES}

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
    tiles, settings, warnings = _frame_tiles(scene, settings, rect)
    # Reconstructed motion blur gathers over the frame after its samples: tiles use steps.
    reconstruct = reconstructs_motion(scene.render, scene.lucent) and tiles is None
    if tiles is not None and reconstructs_motion(scene.render, scene.lucent):
        warnings.append("a frame drawn in tiles draws its motion blur in time steps")
    steps, step_warnings = frame_motion_steps(scene, settings.aa_samples, reconstruct=reconstruct)
    warnings += step_warnings
    if reconstruct:
        settings = replace(
            settings, motion_velocity=shutter_motion(engine, depsgraph, width, height, rect)
        )
    if "vector" in settings.data_passes:
        settings = replace(settings, vector_motion=vector_motion(engine, depsgraph, width, height))
    if scene.lucent.color_grade == "LUT" and settings.color_grade != "LUT":
        warnings.append("Color Grade LUT: " + lut_message(scene.lucent.color_grade_lut))
    if len(steps) > 1 and settings.outline is not None:
        warnings.append("outlines are not drawn with motion blur (they need one instant)")
    for warning in warnings:
        engine.report({"WARNING"}, f"Lucent: {warning}")
    frame = scene.frame_current
    color = depth = output = merged = None
    data_images = {}  # key -> image of the data passes (core/passes.py)
    snapshot_ms = readback_ms = 0.0
    reported = set()
    depth_step = min(range(len(steps)), key=lambda i: abs(steps[i].offset))  # nearest the frame
    total_samples = sum(s.samples for s in steps)
    # A frame drawn in parts (motion steps, tiles) post-processes their sum once (the bloom of
    # the blurred frame, of the frame across its tiles).
    post_after_parts = (len(steps) > 1 or tiles is not None) and post_enabled(settings)
    step_settings = without_post(settings) if post_after_parts else settings
    parts = tiles or [Tile(rect=rect, drawn=rect)]
    engine.update_stats("", "Lucent | rendering")
    try:
        for k, step in enumerate(steps):
            if len(steps) > 1:  # the scene at this step's time (Cycles' motion sync does so)
                engine.frame_set(*frame_and_subframe(frame, step.offset))
            camera_object = scene.camera.evaluated_get(depsgraph) if scene.camera else None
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
            part_settings = replace(
                step_settings,
                aa_samples=step.samples,
                sample_base=sum(s.samples for s in steps[:k]),
                sample_total=total_samples,
            )
            step_color = step_depth = step_vector = None
            data = {}  # the data passes' targets' images, from the step nearest the frame
            for n, part in enumerate(parts):
                camera = camera_from_object(depsgraph, camera_object, width, height, part.drawn)
                done = (k * len(parts) + n) / (len(steps) * len(parts))
                output = renderer.render(
                    snapshot,
                    camera,
                    part_settings,
                    progress=lambda f, done=done: engine.update_progress(
                        done + f / (len(steps) * len(parts))
                    ),
                    should_stop=engine.test_break,
                    sync=stats_path() is not None,
                )
                if output.cancelled:
                    return
                merged = _merge_step_stats(merged, output.stats)
                t = time.perf_counter()
                rows, columns = part.inner
                part_color = output.read_color()[rows, columns]
                step_color = _paste(step_color, part_color, part.rect, rect)
                if settings.use_depth_pass and k == depth_step:
                    step_depth = _paste(
                        step_depth, output.read_depth()[rows, columns], part.rect, rect
                    )
                if settings.data_passes and k == depth_step:
                    for name, image in output.read_data().items():
                        data[name] = _paste(data.get(name), image[rows, columns], part.rect, rect)
                    if settings.vector_motion is not None:
                        vector = output.read_vector()[rows, columns]
                        step_vector = _paste(step_vector, vector, part.rect, rect)
                readback_ms += 1000.0 * (time.perf_counter() - t)
            if len(steps) == 1:
                color = step_color  # as read back: no copy of a frame that may be gigabytes
            else:  # the steps' weighted sum, in place (float32: the weights sum to 1)
                color = np.zeros_like(step_color) if color is None else color
                color += np.float32(step.weight) * step_color
            if step_depth is not None:
                depth = step_depth
            if data:
                camera_to_world = np.linalg.inv(np.asarray(camera.view_matrix, np.float64))
                keys = [key for key in settings.data_passes if key != "vector"]
                data_images = data_pass_images(
                    keys, data, camera_to_world, camera.is_orthographic, settings.mist
                )
            if step_vector is not None:
                data_images["vector"] = np.ascontiguousarray(step_vector, np.float32)
    finally:
        if len(steps) > 1:
            engine.frame_set(frame, 0.0)  # the user's scene as it was
    for warning in output.plan.warnings:
        engine.report({"WARNING"}, f"Lucent: {warning}")
    if post_after_parts:
        color, post_timings, exposure_ev = _post_process(color, settings)
        merged["passes"] += post_timings
        merged["exposure_ev"] = exposure_ev
    color = np.asarray(color, np.float32)

    t = time.perf_counter()
    # Blender's result is already the border rectangle: its coordinates start at the border.
    _x, _y, w, h = rect
    result = engine.begin_result(0, 0, w, h, layer=view_layer.name)
    try:
        layer = result.layers[0]
        layer.passes["Combined"].rect.foreach_set(np.ascontiguousarray(color).ravel())
        if depth is not None:
            layer.passes["Depth"].rect.foreach_set(np.ascontiguousarray(depth).ravel())
        for key, image in data_images.items():
            layer.passes[PASS_NAMES[key]].rect.foreach_set(image.ravel())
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
    stats["width"], stats["height"] = w, h
    stats["motion_steps"] = len(steps)  # 1: no motion blur
    stats["tiles"] = len(parts)  # 1: drawn in one piece
    stats["depth_of_field"] = camera.lens is not None
    stats["plan"] = output.graph.describe()
    engine.update_stats("", f"Lucent | {stats['plan']} | {stats['total_ms']:.0f} ms")
    append_stats(stats)


def _frame_tiles(scene, settings, rect):
    """(the tiles of a frame past the tile size or None, its settings, warnings)."""
    texture_limit = gpu.capabilities.max_texture_size_get()
    screen_occlusion = settings.world_occlusion and settings.world_occlusion_method == "SCREEN"
    margin = tile_margin(screen_occlusion)
    limit = tile_limit(scene.lucent.tile_size, texture_limit, margin)
    if not needs_tiles(rect[2], rect[3], limit):
        return None, settings, []
    fits = not needs_tiles(rect[2], rect[3], texture_limit)
    settings, warnings = tiled_settings(settings, fits, texture_limit)
    return frame_tiles(rect, limit, margin), settings, warnings


def _paste(frame_pixels, part_pixels, part_rect, rect):
    """`part_pixels` (a tile's, rows bottom-up) into the frame's array at `part_rect` (the
    frame's pixels; `rect` the frame's or its border's, where the array starts)."""
    if frame_pixels is None:
        if part_rect == rect:
            return part_pixels
        frame_pixels = np.zeros((rect[3], rect[2], *part_pixels.shape[2:]), part_pixels.dtype)
    x, y, w, h = part_rect
    frame_pixels[y - rect[1] : y - rect[1] + h, x - rect[0] : x - rect[0] + w] = part_pixels
    return frame_pixels


def _post_process(color, settings):
    """The post passes over a frame drawn in parts: at once where it fits one texture, else
    (bloom and exposure left out: tiles.tiled_settings) tile by tile, pixel by pixel."""
    renderer, sync = final_renderer(), stats_path() is not None
    height, width = color.shape[:2]
    limit = gpu.capabilities.max_texture_size_get()
    if not needs_tiles(width, height, limit):
        return renderer.post_process(color, settings, sync=sync)
    timings = []
    for tile in frame_tiles((0, 0, width, height), limit):
        x, y, w, h = tile.rect
        part, part_timings, _ev = renderer.post_process(
            color[y : y + h, x : x + w], settings, sync=sync
        )
        color[y : y + h, x : x + w] = part
        timings += part_timings
    return color, timings, None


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
    render = depsgraph.scene.render
    offsets = shutter_interval(render.motion_blur_shutter, render.motion_blur_position)
    (opened, vp_open), (closed, vp_close) = _scene_at(
        engine, depsgraph, offsets, width, height, rect
    )
    instances = {key: (m, closed.get(key, m)) for key, m in opened.items()}
    return motion_velocity(depsgraph.scene.lucent, instances, vp_open, vp_close)


def vector_motion(engine, depsgraph, width, height):
    """The Vector pass's motion: the scene a frame before (as the opening) and a frame after
    (as the closing), with the whole frame's view-projections (a tile crops them)."""
    full = (0, 0, width, height)
    (before, vp_before), (after, vp_after) = _scene_at(
        engine, depsgraph, (-1.0, 1.0), width, height, full
    )
    instances = {key: (m, after.get(key, m)) for key, m in before.items()}
    return MotionVelocity(instances, vp_before, vp_after)


def _scene_at(engine, depsgraph, offsets, width, height, rect) -> list:
    """[(instance matrices, the camera's view-projection)] with the scene evaluated at the
    frame plus each offset (frames); the frame is put back afterwards."""
    scene = depsgraph.scene
    frame = scene.frame_current
    seen = []
    try:
        for offset in offsets:
            engine.frame_set(*frame_and_subframe(frame, offset))
            camera_object = scene.camera.evaluated_get(depsgraph) if scene.camera else None
            camera = camera_from_object(depsgraph, camera_object, width, height, rect)
            view_projection = np.asarray(camera.projection_matrix) @ camera.view_matrix
            seen.append((instance_matrices(depsgraph), view_projection))
    finally:
        engine.frame_set(frame, 0.0)
    return seen


def frame_motion_steps(scene, samples: int, *, reconstruct: bool = True):
    """(the frame's MotionSteps, warnings): one step at the frame without Motion Blur or
    with it reconstructed (`reconstruct` False: a reconstructing frame in steps too)."""
    render = scene.render
    if (
        not render.use_motion_blur
        or render.motion_blur_shutter <= 0.0
        or (reconstruct and reconstructs_motion(render, scene.lucent))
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
