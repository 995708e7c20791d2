"""Warm render timing for the report scripts: the best of a few F12 renders of the current
scene after the first (which compiles the shaders and fills the caches), and the sample
counts that make Lucent, Workbench and EEVEE render alike."""

import time

import bpy


def warm_render_seconds(repeats: int = 3) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        bpy.ops.render.render(write_still=False)
        times.append(time.perf_counter() - start)
    return min(times[1:]) if len(times) > 1 else times[0]


def warm_engine_seconds(scene, engine: str, runs: int) -> float:
    """The best of `runs` renders with `engine` after a first one."""
    scene.render.engine = engine
    return warm_render_seconds(runs + 1)


# The sample counts Workbench's render_aa offers.
WORKBENCH_SAMPLES = {1, 5, 8, 11, 16, 32}


def match_samples(scene, samples: int):
    """`samples` AA samples for Lucent, EEVEE and, where it has that count, Workbench."""
    scene.lucent.aa_samples = samples
    scene.eevee.taa_render_samples = samples
    if samples in WORKBENCH_SAMPLES:
        scene.display.render_aa = "OFF" if samples == 1 else str(samples)
