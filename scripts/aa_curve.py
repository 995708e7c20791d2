"""Anti-aliasing against error (docs/BENCHMARKS.md "AA samples against error"): the demo scene
rendered with 1 ... 64 AA samples against its 256-sample frame, each count's warm F12 time
beside its error: the mean absolute error over the mean of the reference (RGB, scene-linear)
and the worst pixels (the 99.9th percentile and the largest per-pixel error, in the same
unit: those are the edges), every sample shaded and, as a second row per count, shaded once
a pixel (Shade: Once a Pixel, surface/decoupled_plan.py). The table a later error-budget
mode would choose from.

    .venv/bin/python scripts/aa_curve.py [--size 960x540] [--counts 1,2,4,8,16,32,64]
        [--reference 256] [--runs 2] [--json out.json]
"""

import argparse
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402, F401  (before devkit: it imports bpy's modules)
import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402
from devkit.render_io import render_passes  # noqa: E402
from devkit.timing import warm_engine_seconds  # noqa: E402


def _errors(image, reference):
    per_pixel = np.abs(image[..., :3] - reference[..., :3]).mean(axis=-1)
    scale = float(reference[..., :3].mean())
    return {
        "mean": float(per_pixel.mean()) / scale,
        "p999": float(np.percentile(per_pixel, 99.9)) / scale,
        "max": float(per_pixel.max()) / scale,
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(960, 540)
    )
    parser.add_argument(
        "--counts", type=lambda t: [int(v) for v in t.split(",")], default=[1, 2, 4, 8, 16, 32, 64]
    )
    parser.add_argument("--reference", type=int, default=256)
    parser.add_argument("--runs", type=int, default=2)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    load_lucent()
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    scene.render.resolution_x, scene.render.resolution_y = args.size
    folder = Path(tempfile.mkdtemp(prefix="lucent_aa_"))
    scene.lucent.aa_samples, scene.lucent.aa_shading = args.reference, "SAMPLE"
    reference = render_passes(scene, folder, "reference")["Combined"]
    rows = []
    for count in args.counts:
        for shading in ("SAMPLE", "PIXEL") if count > 1 else ("SAMPLE",):
            scene.lucent.aa_samples, scene.lucent.aa_shading = count, shading
            image = render_passes(scene, folder, f"aa{count}{shading}")["Combined"]
            seconds = warm_engine_seconds(scene, "LUCENT", args.runs)
            row = {"samples": count, "shading": shading, "seconds": seconds}
            row.update(_errors(image, reference))
            rows.append(row)
            print(json.dumps(row), flush=True)
    scene.lucent.aa_shading = "SAMPLE"
    print(
        "\n| AA samples | shaded | warm frame | mean error | worst 0.1 % of pixels | worst pixel |"
    )
    print("|---|---|---|---|---|---|")
    for r in rows:
        shaded = "every sample" if r["shading"] == "SAMPLE" else "once a pixel"
        print(
            f"| {r['samples']} | {shaded} | {r['seconds']:.3f} s | {100 * r['mean']:.3f} % "
            f"| {100 * r['p999']:.2f} % | {100 * r['max']:.1f} % |"
        )
    if args.json:
        args.json.write_text(json.dumps({"reference_samples": args.reference, "rows": rows}))


if __name__ == "__main__":
    main()
