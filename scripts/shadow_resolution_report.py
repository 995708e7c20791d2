"""Shadow maps fitted to the screen against every map at Map Size (docs/SHADOWS.md "Tiles and
resolution"; Render > Shadows > Resolution): warm F12 frames of devkit/many_lights_scene.py
with N shadowed point lights, Workbench in the same process, the atlas each fills (lights
given shadows, tiles, pages, the shadow passes' time) and each frame's error against Cycles
(max bounces 0; mean |difference| / Cycles' mean, RGB; the worst 1 % of pixels).

    .venv/bin/python scripts/shadow_resolution_report.py [--size 960x540] [--samples 8]
        [--lights 16,64] [--evaluation PIXEL] [--runs 2] [--error-size 480x270]
        [--cycles-samples 64] [--view across|street]
"""

import argparse
import json
import math
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402, F401  (first: it makes bmesh and gpu importable)
import numpy as np  # noqa: E402

from devkit.builders import empty_scene  # noqa: E402
from devkit.comparison_scene import setup_cycles  # noqa: E402
from devkit.load import load_lucent  # noqa: E402
from devkit.many_lights_scene import build  # noqa: E402
from devkit.render_io import render_passes  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402

MODES = ("FIXED", "SCREEN")


def size_of(text):
    return tuple(int(v) for v in text.split("x"))


# The scene's own camera looks across the floor from 26 m; "street" stands at its edge at eye
# height looking along it, so most lights and what they shadow are far and small on screen.
STREET_CAMERA = ((0.0, -15.0, 1.7), (math.radians(84.0), 0.0, 0.0))


def scene_of(count, size, samples, evaluation, view):
    scene = empty_scene(*size)
    build(scene, count, count)
    if view == "street":
        scene.camera.location, scene.camera.rotation_euler = STREET_CAMERA
    match_samples(scene, samples)
    scene.lucent.shadow_evaluation = evaluation
    return scene


def frames_stats(path, first):
    """The stats of the frames from line `first` on (the first: the maps drawn afresh)."""
    return [json.loads(line) for line in path.read_text().splitlines()[first:]]


def atlas_of(cold):
    """Lights shadowed, tiles, pages (MiB), the first frame's shadow-map passes."""
    tiles = [t[3] for t in cold["shadow_tiles"] if t[3]]
    shadow_ms = sum(p["ms"] for p in cold["passes"] if p["name"].startswith("shadow["))
    mib = cold["shadow_pages"] * cold["shadow_page_size"] ** 2 * 4 / 2**20
    return (
        f"{cold['shadowed_lights']} | {len(tiles)}, {int(np.mean(tiles)) if tiles else 0} "
        f"texels wide (mean) | {cold['shadow_pages']} ({mib:.0f} MiB) | {shadow_ms:.0f} ms"
    )


def error(image, reference):
    relative = np.abs(image - reference).mean(axis=-1) / reference.mean()
    return f"{100 * relative.mean():.2f} %, {100 * np.percentile(relative, 99):.1f} %"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=size_of, default=(960, 540))
    parser.add_argument("--error-size", type=size_of, default=(480, 270))
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--lights", default="16,64")
    parser.add_argument("--evaluation", default="PIXEL", choices=("SAMPLE", "PIXEL"))
    parser.add_argument("--runs", type=int, default=2)
    parser.add_argument("--cycles-samples", type=int, default=64)
    parser.add_argument("--view", default="across", choices=("across", "street"))
    args = parser.parse_args(argv)
    load_lucent()
    folder = Path(tempfile.mkdtemp(prefix="lucent_tiles_"))
    stats_path = folder / "stats.jsonl"
    os.environ["LUCENT_STATS"] = str(stats_path)
    print(
        "| shadowed point lights | Resolution | warm frame | against Workbench | lights "
        "shadowed | tiles | pages | shadow maps drawn (first frame) | error against Cycles "
        "(mean, worst 1 %) |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for count in map(int, args.lights.split(",")):
        scene = scene_of(count, args.size, args.samples, args.evaluation, args.view)
        workbench = warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs)
        rows = {}
        for mode in MODES:
            scene.lucent.shadow_resolution = mode
            first = len(stats_path.read_text().splitlines()) if stats_path.exists() else 0
            seconds = warm_engine_seconds(scene, "LUCENT", args.runs)
            cold = frames_stats(stats_path, first)[0]
            rows[mode] = (seconds, atlas_of(cold))
        small = scene_of(count, args.error_size, args.samples, args.evaluation, args.view)
        small.render.engine = "CYCLES"
        setup_cycles(small, args.cycles_samples, pixel_filter="BLACKMAN_HARRIS")
        reference = render_passes(small, folder, "cycles")["Combined"][..., :3]
        small.render.engine = "LUCENT"
        for mode in MODES:
            small.lucent.shadow_resolution = mode
            image = render_passes(small, folder, mode)["Combined"][..., :3]
            seconds, atlas = rows[mode]
            print(
                f"| {count} | {mode} | {seconds:.3f} s | {seconds / workbench:.2f}× "
                f"({workbench:.3f} s) | {atlas} | {error(image, reference)} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
