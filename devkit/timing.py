"""Warm render timing for the report scripts: the best of a few F12 renders of the current
scene after the first (which compiles the shaders and fills the caches)."""

import time

import bpy


def warm_render_seconds(repeats: int = 3) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        bpy.ops.render.render(write_still=False)
        times.append(time.perf_counter() - start)
    return min(times[1:]) if len(times) > 1 else times[0]
