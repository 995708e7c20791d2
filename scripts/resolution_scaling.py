"""Cost against resolution (docs/BENCHMARKS.md "Resolution"): the demo scene (Principled
materials, a texture, shadow maps) at 256 ... 8K wide, 16:9, warm F12 frames at 8 AA
samples, against Workbench and (up to --eevee-max wide) EEVEE in this process.

    .venv/bin/python scripts/resolution_scaling.py [--widths 256,512,960,1920,3840,7680]
        [--samples 8] [--runs 1] [--eevee-max 1920] [--json out.json]
"""

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402, F401  (before devkit: it imports bpy's modules)

from devkit.builders import EEVEE  # noqa: E402
from devkit.load import load_lucent  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--widths",
        type=lambda t: [int(v) for v in t.split(",")],
        default=[256, 512, 960, 1920, 3840, 7680],
    )
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--runs", type=int, default=1)
    parser.add_argument("--eevee-max", type=int, default=1920)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    load_lucent()
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    match_samples(scene, args.samples)
    rows = []
    for width in args.widths:
        scene.render.resolution_x, scene.render.resolution_y = width, round(width * 9 / 16)
        row = {"width": width, "height": scene.render.resolution_y}
        row["lucent_s"] = warm_engine_seconds(scene, "LUCENT", args.runs)
        row["workbench_s"] = warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs)
        if width <= args.eevee_max:
            row["eevee_s"] = warm_engine_seconds(scene, EEVEE, 1)
        rows.append(row)
        print(json.dumps(row), flush=True)
    print("\n| size | Lucent | Workbench | EEVEE | Lucent / Workbench | Lucent per megapixel |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        eevee = f"{r['eevee_s']:.2f} s" if "eevee_s" in r else "–"
        megapixels = r["width"] * r["height"] / 1e6
        print(
            f"| {r['width']}×{r['height']} | {r['lucent_s']:.2f} s | {r['workbench_s']:.2f} s "
            f"| {eevee} | {r['lucent_s'] / r['workbench_s']:.2f}× "
            f"| {r['lucent_s'] / megapixels:.2f} s |"
        )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
