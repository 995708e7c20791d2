"""F12, `blender -b … -f` and bpy renders: snapshot, render, write the passes (the frame's
parts: its motion steps, frame_motion.py, and its tiles, core/tiles.py; their images put
together and written, frame_images.py)."""

import time
from dataclasses import replace

import gpu
import numpy as np

from .core.cryptomatte import cryptomatte_metadata, merge_steps
from .core.light_groups import group_pass_name, group_settings, group_snapshot
from .core.motion_blur import frame_and_subframe
from .core.post.post_options import (
    lut_message,
    post_enabled,
    reconstructs_motion,
    without_post,
)
from .core.renderer import Renderer
from .core.tiles import Tile, frame_tiles, needs_tiles, tile_limit, tile_margin, tiled_settings
from .frame_images import StepImages, write_result
from .frame_motion import frame_motion_steps, shutter_motion, vector_motion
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
    settings, tiles, steps = _frame_setup(engine, depsgraph, width, height, rect)
    frame = scene.frame_current
    color = depth = output = merged = None
    light_groups = {}  # light group -> its colour, summed over the steps
    crypto_steps = []  # each time step's (weight, Cryptomatte passes) where several
    data_images = {}  # key -> image of the data passes (core/passes.py)
    metadata = {}  # field -> text of the render result's stamp data (Cryptomatte's)
    snapshot_ms = readback_ms = 0.0
    reported = set()
    depth_step = min(range(len(steps)), key=lambda i: abs(steps[i].offset))  # nearest the frame
    total_samples = sum(s.samples for s in steps)
    # A frame drawn in parts (motion steps, tiles) post-processes their sum once (the bloom of
    # the blurred frame, of the frame across its tiles).
    post_after_parts = (len(steps) > 1 or tiles is not None) and post_enabled(settings)
    step_settings = without_post(settings) if post_after_parts else settings
    parts = tiles or [Tile(rect=rect, drawn=rect)]
    groups = settings.light_groups
    # The groups the frame's own render cannot draw beside its colour are rendered apart
    # (core/light_groups.py); their count is known after the first render.
    apart = groups
    share = len(steps) * len(parts) * (1 + len(apart))  # each render's share of the progress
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
            images = StepImages(
                rect, settings, with_passes=k == depth_step, with_cryptomatte=len(steps) > 1
            )
            group_snapshots = {}
            for n, part in enumerate(parts):
                camera = camera_from_object(depsgraph, camera_object, width, height, part.drawn)
                first = (k * len(parts) + n) * (1 + len(apart))  # this part's first render
                drawn = _render(engine, snapshot, camera, part_settings, first / share, share)
                if drawn.cancelled:
                    return
                t = time.perf_counter()
                output = drawn  # the frame's own render: its plan, warnings and stats
                merged = _merge_step_stats(merged, drawn.stats)
                images.add(drawn, part)
                for group, image in drawn.read_light_groups().items():
                    images.add_light_group(group, image, part)
                readback_ms += 1000.0 * (time.perf_counter() - t)
                apart = tuple(g for g in groups if g not in drawn.plan.light_groups)
                share = len(steps) * len(parts) * (1 + len(apart))
                for r, group in enumerate(apart, 1):
                    if group not in group_snapshots:
                        group_snapshots[group] = group_snapshot(snapshot, group)
                    drawn = _render(
                        engine,
                        group_snapshots[group],
                        camera,
                        group_settings(part_settings),
                        (first + r) / share,
                        share,
                    )
                    if drawn.cancelled:
                        return
                    t = time.perf_counter()
                    merged["passes"].append(
                        {"name": f"light_group[{group}]", "ms": drawn.stats["total_ms"]}
                    )
                    images.add_light_group(group, drawn.read_color(), part)
                    readback_ms += 1000.0 * (time.perf_counter() - t)
            several = len(steps) > 1
            color = _step_sum(color, images.color, step.weight, several)
            for group, image in images.light_groups.items():
                light_groups[group] = _step_sum(
                    light_groups.get(group), image, step.weight, several
                )
            if images.with_passes:
                depth, data_images = images.depth, images.pass_images(camera)
                if settings.cryptomatte is not None:
                    metadata = cryptomatte_metadata(view_layer.name, snapshot, settings.cryptomatte)
            if images.with_cryptomatte:  # this step's passes (the nearest step's: made above)
                crypto = data_images if images.with_passes else images.cryptomatte_images()
                crypto_steps.append((step.weight, crypto))
    finally:
        if len(steps) > 1:
            engine.frame_set(frame, 0.0)  # the user's scene as it was
    for warning in output.plan.warnings:
        engine.report({"WARNING"}, f"Lucent: {warning}")
    if post_after_parts:
        color, post_timings, exposure_ev = _post_process(color, settings)
        merged["passes"] += post_timings
        merged["exposure_ev"] = exposure_ev
    if crypto_steps:  # the coverage of every step's samples, as Cycles' over the shutter
        data_images.update(merge_steps(crypto_steps, settings.cryptomatte))
    for group, image in light_groups.items():  # Cycles' passes are RGB
        data_images[group_pass_name(group)] = np.ascontiguousarray(image[..., :3], np.float32)
    write_ms = write_result(engine, view_layer, rect, color, depth, data_images, metadata)

    stats = merged
    stats["passes"] = [
        {"name": "snapshot", "ms": snapshot_ms},
        *stats["passes"],
        {"name": "readback", "ms": readback_ms},
        {"name": "write_result", "ms": write_ms},
    ]
    stats["total_ms"] = 1000.0 * (time.perf_counter() - start)
    stats["frame"] = frame
    stats["width"], stats["height"] = rect[2], rect[3]
    stats["motion_steps"] = len(steps)  # 1: no motion blur
    stats["tiles"] = len(parts)  # 1: drawn in one piece
    stats["depth_of_field"] = camera.lens is not None
    stats["plan"] = output.graph.describe()
    engine.update_stats("", f"Lucent | {stats['plan']} | {stats['total_ms']:.0f} ms")
    append_stats(stats)


def _render(engine, snapshot, camera, settings, done, share):
    """One render of the frame's (`done` of its progress before it, `share` its part)."""
    return final_renderer().render(
        snapshot,
        camera,
        settings,
        progress=lambda f: engine.update_progress(done + f / share),
        should_stop=engine.test_break,
        sync=stats_path() is not None,
    )


def _frame_setup(engine, depsgraph, width, height, rect) -> tuple:
    """(settings, tiles or None, motion steps) of this frame, its warnings reported: the
    tiles' changes to the settings, the motion each kind of motion blur and the Vector pass
    read (the scene evaluated at other times)."""
    scene = depsgraph.scene
    settings = render_settings(scene, depsgraph.view_layer_eval)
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
    return settings, tiles, steps


def _frame_tiles(scene, settings, rect):
    """(the tiles of a frame past the tile size or None, its settings, warnings)."""
    texture_limit = gpu.capabilities.max_texture_size_get()
    margin = tile_margin(settings)
    limit = tile_limit(scene.lucent.tile_size, texture_limit, margin)
    if not needs_tiles(rect[2], rect[3], limit):
        return None, settings, []
    fits = not needs_tiles(rect[2], rect[3], texture_limit)
    settings, warnings = tiled_settings(settings, fits, texture_limit)
    return frame_tiles(rect, limit, margin), settings, warnings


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


def _step_sum(total, image, weight, several):
    """A frame's image summed over its time steps: the one step's as read back (no copy of a
    frame that may be gigabytes), else the steps' weighted sum, in place (float32: the weights
    sum to 1)."""
    if not several:
        return image
    total = np.zeros_like(image) if total is None else total
    total += np.float32(weight) * image
    return total


def _merge_step_stats(merged, stats):
    """One frame's stats from its motion steps': the passes of every step in order, the
    counts summed (a frame without motion blur: its one render's)."""
    if merged is None:
        return dict(stats, passes=list(stats["passes"]))
    merged["passes"] += stats["passes"]
    for key in ("samples", "draw_calls", "triangles", "shader_variants_compiled", "world_bake_ms"):
        merged[key] += stats[key]
    return merged
