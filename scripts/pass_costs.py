"""What the render passes add to a frame (docs/PASSES.md "Cost"): the demo scene at 960 x 540
and 8 AA samples, warm F12 renders writing a 32-bit multilayer EXR, with Combined alone, with
Depth, with the data pass's (Depth, Mist, Normal, Position, Object and Material Index), with
Diffuse Color and Emission, Vector, Environment, Ambient Occlusion, Shadow, Cryptomatte (object,
material and asset, 6 levels) and one light group (the scene's first light in it); round robin,
the best of --runs after a first.

    .venv/bin/python scripts/pass_costs.py [--size 960x540] [--samples 8] [--runs 3]
        [--no-write] [--cases combined,light_group]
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
    "material": ("diffuse_color", "emit"),
    "vector": ("vector",),
    "environment": ("environment",),
    "ambient_occlusion": ("ambient_occlusion",),
    "shadow": ("shadow",),
    "cryptomatte": ("cryptomatte_object", "cryptomatte_material", "cryptomatte_asset"),
    "light_group": (LIGHT_GROUP := "@light_group",),  # not a view-layer flag: a group
}
FLAGS = sorted({flag for flags in CASES.values() for flag in flags} - {LIGHT_GROUP})


def _render_seconds(write: bool) -> float:
    start = time.perf_counter()
    bpy.ops.render.render(write_still=write)
    return time.perf_counter() - start


def _set_case(scene, folder, case):
    layer = scene.view_layers[0]
    for flag in FLAGS:
        setattr(layer, f"use_pass_{flag}", flag in CASES[case])
    for group in list(layer.lightgroups):
        layer.lightgroups.remove(group)
    if LIGHT_GROUP in CASES[case]:
        layer.lightgroups.add(name="key")
        next(o for o in scene.objects if o.type == "LIGHT").lightgroup = "key"
    prepare_output(scene, folder, case)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(960, 540)
    )
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument(
        "--no-write", action="store_true", help="render without writing the EXR file"
    )
    parser.add_argument(
        "--cases", default=",".join(CASES), help=f"which of {', '.join(CASES)} (combined first)"
    )
    args = parser.parse_args(argv)
    cases = ["combined"] + [c for c in args.cases.split(",") if c in CASES and c != "combined"]
    load_lucent()
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    scene.render.resolution_x, scene.render.resolution_y = args.size
    scene.lucent.aa_samples = args.samples
    folder = Path(tempfile.mkdtemp(prefix="lucent_passes_"))
    times = {case: [] for case in cases}
    for run in range(args.runs + 1):  # round robin: each case's best after a first
        for case in cases:
            _set_case(scene, folder, case)
            seconds = _render_seconds(not args.no_write)
            if run:
                times[case].append(seconds)
    rows = {case: min(values) for case, values in times.items()}
    print(json.dumps(rows), flush=True)
    base = rows["combined"]
    print("\n| passes | warm frame | added |")
    print("|---|---|---|")
    for case, seconds in rows.items():
        print(f"| {case} | {seconds:.3f} s | {100 * (seconds / base - 1):+.1f} % |")


if __name__ == "__main__":
    main()
