"""What the render passes add to a frame (docs/PASSES.md "Cost"): the demo scene at 960 x 540
and 8 AA samples, warm F12 renders writing a 32-bit multilayer EXR, with Combined alone,
with Depth, and with every data pass Lucent writes (Depth, Mist, Normal, Position, Object
and Material Index); the best of --runs after a first.

    .venv/bin/python scripts/pass_costs.py [--size 960x540] [--samples 8] [--runs 3]
"""

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402

from devkit.load import load_lucent  # noqa: E402
from devkit.render_io import prepare_output  # noqa: E402

CASES = {
    "combined": (),
    "depth": ("z",),
    "data": ("z", "mist", "normal", "position", "object_index", "material_index"),
}


def _seconds(scene, runs: int) -> float:
    times = []
    for _ in range(runs + 1):
        start = time.perf_counter()
        bpy.ops.render.render(write_still=True)
        times.append(time.perf_counter() - start)
    return min(times[1:])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(960, 540)
    )
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args(argv)
    load_lucent()
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    scene.render.resolution_x, scene.render.resolution_y = args.size
    scene.lucent.aa_samples = args.samples
    layer = scene.view_layers[0]
    folder = Path(tempfile.mkdtemp(prefix="lucent_passes_"))
    rows = {}
    for case, flags in CASES.items():
        for flag in CASES["data"]:
            setattr(layer, f"use_pass_{flag}", flag in flags)
        prepare_output(scene, folder, case)
        rows[case] = _seconds(scene, args.runs)
        print(json.dumps({"case": case, "seconds": rows[case]}), flush=True)
    base = rows["combined"]
    print("\n| passes | warm frame | added |")
    print("|---|---|---|")
    for case, seconds in rows.items():
        print(f"| {case} | {seconds:.3f} s | {100 * (seconds / base - 1):+.1f} % |")


if __name__ == "__main__":
    main()
