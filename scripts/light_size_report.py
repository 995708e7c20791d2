"""Light size for glossy highlights: time against error of the disc quadrature
(shaders/lighting/lights.glsl light_disc_direction) for each Light Size Samples count.

    .venv/bin/python scripts/light_size_report.py [--radii 0.25,1.0] [--samples 1,4,8,16,32]
        [--cycles-samples 256] [--size 288x64] [--time-size 1440x320] [--runs 5] [--aa 8]

Error: the six Principled spheres of devkit/principled_scene.py under a point light of the
given radius (and a sun), against Cycles (max bounces 0), mean |dY| / mean Y per sphere;
Lucent's --aa samples all at the pixel centre (the comparison's Cycles is not pixel-filtered),
each turning the spiral, as a render's samples do. Time: the same scene
at --time-size with 8 AA samples, warm, median of --runs renders in this process.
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


def _errors(ps, render_passes, tmp, radius, counts, cycles_samples, size, aa):
    names = list(ps.SPHERES)
    cycles = ps.render_cycles(tmp, samples=cycles_samples, size=size, light_radius=radius)
    index = ps.index_pass(cycles)
    rows = {}
    for count in counts:
        scene = ps.build_scene("LUCENT", size=size, light_radius=radius)
        # Each AA sample turns the spiral; at the pixel centre, as the reference is unfiltered.
        scene.lucent.aa_samples = aa
        scene.render.filter_size = 0.0
        scene.lucent.light_size_samples = count
        out = render_passes(scene, tmp, f"lucent_{count}")
        errors = ps.per_sphere_errors(out["Combined"], cycles["Combined"], index, names)
        rows[count] = [100 * errors[n] for n in names]
    return rows


def _time(ps, count, size, runs):
    import bpy

    scene = ps.build_scene("LUCENT", size=size, light_radius=1.0)
    scene.lucent.aa_samples = 8
    scene.lucent.light_size_samples = count
    scene.render.filepath = str(Path(tempfile.gettempdir()) / "lucent_light_size")
    bpy.ops.render.render()  # warm: shaders compiled, buffers uploaded
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        bpy.ops.render.render()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--radii", default="0.25,1.0")
    parser.add_argument("--samples", default="1,4,8,16,32")
    parser.add_argument("--cycles-samples", type=int, default=256)
    parser.add_argument("--size", default="288x64")
    parser.add_argument("--time-size", default="1440x320")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--aa", type=int, default=8, help="Lucent AA samples for the error")
    args = parser.parse_args(argv)
    counts = [int(c) for c in args.samples.split(",")]
    size = tuple(int(v) for v in args.size.split("x"))
    time_size = tuple(int(v) for v in args.time_size.split("x"))
    load_lucent()
    from devkit import principled_scene as ps
    from devkit.render_io import render_passes

    names = list(ps.SPHERES)
    for radius in (float(r) for r in args.radii.split(",")):
        with tempfile.TemporaryDirectory() as tmp:
            rows = _errors(
                ps, render_passes, tmp, radius, counts, args.cycles_samples, size, args.aa
            )
        print(
            f"\nradius {radius} m; Lucent {args.aa} AA samples at the pixel centre; Cycles "
            f"{args.cycles_samples} spp; mean |dY| / mean Y, %\n"
        )
        print("| samples | " + " | ".join(names) + " | mean | worst |")
        print("|---|" + "---|" * (len(names) + 2))
        for count, values in rows.items():
            cells = " | ".join(f"{v:.2f}" for v in values)
            print(f"| {count} | {cells} | {np.mean(values):.2f} | {max(values):.2f} |")
    print(f"\nwarm frame, {time_size[0]}x{time_size[1]}, 8 AA samples, median of {args.runs}\n")
    print("| samples | seconds |")
    print("|---|---|")
    for count in counts:
        print(f"| {count} | {_time(ps, count, time_size, args.runs):.3f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
