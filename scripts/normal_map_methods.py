"""Normal mapping per pixel against the thesis's per-vertex light-space variant (7.1.3):
error against Cycles and against per pixel, and the warm frame time of each.

    .venv/bin/python scripts/normal_map_methods.py [--segments 32,8] [--time-size 1280x720]
        [--runs 5]

The scene is devkit/normal_map_scene.py's normal-mapped sphere (a random 8-bit normal map, Principled with
specular, a point light close by); errors are mean |d| / mean over the covered pixels, one
sample per pixel as Cycles' reference; the time is 8 AA samples at --time-size, median, each
method twice in alternation.
"""

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

# Each twice, alternating: the first render of a process carries warm-up the others do not.
METHODS = ("VERTEX_LIGHT_SPACE", "PER_PIXEL", "VERTEX_LIGHT_SPACE", "PER_PIXEL")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--segments", default="32,8")
    parser.add_argument("--time-size", default="1280x720")
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args(argv)
    load_lucent()
    import bpy

    from devkit.comparison_scene import render_against_cycles
    from devkit.normal_map_scene import vertex_space_scene
    from devkit.render_io import render_passes

    print("| segments | per pixel vs Cycles | per vertex vs Cycles | per vertex vs per pixel |")
    print("|---|---|---|---|")
    for segments in (int(s) for s in args.segments.split(",")):
        with tempfile.TemporaryDirectory() as tmp:
            cycles, per_pixel, covered = render_against_cycles(
                vertex_space_scene("PER_PIXEL", segments), tmp
            )
            scene = vertex_space_scene("VERTEX_LIGHT_SPACE", segments)("LUCENT")
            scene.lucent.aa_samples = 1
            vertex = render_passes(scene, tmp, "vertex")["Combined"]
        ref, pp, vv = (a[..., :3][covered] for a in (cycles, per_pixel, vertex))
        m = ref.mean()
        cells = [
            np.abs(pp - ref).mean() / m,
            np.abs(vv - ref).mean() / m,
            np.abs(vv - pp).mean() / m,
        ]
        print(f"| {segments} | " + " | ".join(f"{100 * c:.2f} %" for c in cells) + " |")
    width, height = (int(v) for v in args.time_size.split("x"))
    print(f"\nwarm frame, {width}x{height}, 8 AA samples, median of {args.runs}\n")
    print("| method | seconds |")
    print("|---|---|")
    for method in METHODS:
        scene = vertex_space_scene(method, 64)("LUCENT")
        scene.render.resolution_x, scene.render.resolution_y = width, height
        scene.lucent.aa_samples = 8
        scene.render.filepath = str(Path(tempfile.gettempdir()) / "lucent_normal_map_methods")
        bpy.ops.render.render()
        times = []
        for _ in range(args.runs):
            start = time.perf_counter()
            bpy.ops.render.render()
            times.append(time.perf_counter() - start)
        print(f"| {method} | {statistics.median(times):.3f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
