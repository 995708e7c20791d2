"""Cost against the count of lights (docs/LIGHTS.md): devkit/many_lights_scene.py (a floor
and 25 spheres under 1 ... 4096 point lights of one total power), warm F12 frames at 960 x 540
and 8 AA samples, Lucent (its light grid, and unculled where --brute-max allows), Workbench
and EEVEE in this process; and what the light threshold costs in light: each count's frame at
--error-size, 1 sample, against the same frame with threshold 0 (every light whole, Cycles'
sum), mean |difference| / mean.

    .venv/bin/python scripts/light_scaling.py [--lights 1,4,16,64,256,1024,4096]
        [--shadowed 4,16,64] [--size 960x540] [--samples 8] [--runs 2] [--brute-max 256]
        [--eevee-max 4096] [--sweep-lights 256] [--thresholds 0.1,0.03,0.01,0.003,0.001,0]
        [--json out.json] [--plot docs/light_scaling.png]
"""

import argparse
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402, F401  (first: it makes bmesh and gpu importable)
import numpy as np  # noqa: E402

from devkit.builders import EEVEE, empty_scene  # noqa: E402
from devkit.load import load_lucent  # noqa: E402
from devkit.many_lights_scene import build  # noqa: E402
from devkit.render_io import render_passes  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402


def counts(text):
    return [int(v) for v in text.split(",") if v.strip()]


def prepare(count, shadowed, size, samples):
    scene = empty_scene(*size)
    build(scene, count, shadowed)
    match_samples(scene, samples)
    return scene


def threshold_error(count, size, folder):
    """Mean |grid - exact| / mean exact at `size`, 1 sample (exact: threshold 0)."""
    scene = prepare(count, 0, size, 1)
    culled = render_passes(scene, folder, "culled")["Combined"][..., :3]
    scene.eevee.light_threshold = 0.0
    exact = render_passes(scene, folder, "exact")["Combined"][..., :3]
    return float(np.abs(culled - exact).mean() / exact.mean())


def measure(count, shadowed, args, folder):
    scene = prepare(count, shadowed, args.size, args.samples)
    row = {"lights": count, "shadowed": shadowed}
    row["lucent_grid_s"] = warm_engine_seconds(scene, "LUCENT", args.runs)
    if count <= args.brute_max:
        scene.lucent.light_culling = "NONE"
        row["lucent_unculled_s"] = warm_engine_seconds(scene, "LUCENT", args.runs)
        scene.lucent.light_culling = "GRID"
    row["workbench_s"] = warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs)
    if count <= args.eevee_max:
        row["eevee_s"] = warm_engine_seconds(scene, EEVEE, 1)
    if not shadowed:
        row["threshold_error"] = threshold_error(count, args.error_size, folder)
    return row


def threshold_sweep(count, thresholds, args, folder):
    """Time (at --size, --samples) and error (at --error-size, 1 sample, against threshold 0)
    of `count` lights at each threshold."""
    rows = []
    exact_scene = prepare(count, 0, args.error_size, 1)
    exact_scene.eevee.light_threshold = 0.0
    exact = render_passes(exact_scene, folder, "exact")["Combined"][..., :3]
    for threshold in thresholds:
        scene = prepare(count, 0, args.error_size, 1)
        scene.eevee.light_threshold = threshold
        rgb = render_passes(scene, folder, "swept")["Combined"][..., :3]
        scene = prepare(count, 0, args.size, args.samples)
        scene.eevee.light_threshold = threshold
        rows.append(
            {
                "lights": count,
                "threshold": threshold,
                "lucent_grid_s": warm_engine_seconds(scene, "LUCENT", args.runs),
                "error": float(np.abs(rgb - exact).mean() / exact.mean()),
                "light_lost": float(1.0 - rgb.mean() / exact.mean()),
            }
        )
        print(json.dumps(rows[-1]), flush=True)
    return rows


def table(rows):
    lines = [
        "| lights | shadowed | Lucent (grid) | unculled | Workbench | EEVEE | Lucent / Workbench "
        "| Lucent / EEVEE | threshold's error |",
        "|---|---|---|---|---|---|---|---|---|",
    ]

    def seconds(row, key):
        return f"{row[key]:.3f} s" if key in row else "–"

    for r in rows:
        wb = r["lucent_grid_s"] / r["workbench_s"]
        ev = f"{r['lucent_grid_s'] / r['eevee_s']:.2f}×" if "eevee_s" in r else "–"
        err = f"{100 * r['threshold_error']:.2f} %" if "threshold_error" in r else "–"
        lines.append(
            f"| {r['lights']} | {r['shadowed']} | {seconds(r, 'lucent_grid_s')} "
            f"| {seconds(r, 'lucent_unculled_s')} | {seconds(r, 'workbench_s')} "
            f"| {seconds(r, 'eevee_s')} | {wb:.2f}× | {ev} | {err} |"
        )
    return "\n".join(lines)


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plain = [r for r in rows if not r["shadowed"]]
    figure, axes = plt.subplots(figsize=(6.4, 4.0))
    for key, label in (
        ("lucent_grid_s", "Lucent, light grid"),
        ("lucent_unculled_s", "Lucent, unculled"),
        ("workbench_s", "Workbench"),
        ("eevee_s", "EEVEE"),
    ):
        points = [(r["lights"], r[key]) for r in plain if key in r]
        if points:
            axes.plot(*zip(*points, strict=True), marker="o", label=label)
    axes.set_xscale("log", base=2)
    axes.set_yscale("log")
    axes.set_xlabel("point lights (one total power)")
    axes.set_ylabel("warm frame (s)")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=120)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lights", type=counts, default=[1, 4, 16, 64, 256, 1024, 4096])
    parser.add_argument("--shadowed", type=counts, default=[4, 16, 64], help="'' for none")
    parser.add_argument(
        "--size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(960, 540)
    )
    parser.add_argument(
        "--error-size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(240, 135)
    )
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--runs", type=int, default=2, help="warm renders per engine (best)")
    parser.add_argument("--brute-max", type=int, default=256, help="unculled up to this count")
    parser.add_argument("--eevee-max", type=int, default=4096, help="EEVEE up to this count")
    parser.add_argument("--sweep-lights", type=int, default=256, help="lights of the sweep")
    parser.add_argument(
        "--thresholds",
        type=lambda t: [float(v) for v in t.split(",")],
        default=[0.1, 0.03, 0.01, 0.003, 0.001, 0.0],
    )
    parser.add_argument("--json", type=Path)
    parser.add_argument("--plot", type=Path)
    args = parser.parse_args(argv)
    load_lucent()
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        configs = [(n, 0) for n in args.lights] + [(n, n) for n in args.shadowed]
        for count, shadowed in configs:
            rows.append(measure(count, shadowed, args, folder))
            print(json.dumps(rows[-1]), flush=True)
        sweep = threshold_sweep(args.sweep_lights, args.thresholds, args, folder)
    print(table(rows))
    print("\n| threshold | frame | mean error | light lost |\n|---|---|---|---|")
    for r in sweep:
        print(
            f"| {r['threshold']:g} | {r['lucent_grid_s']:.3f} s | {100 * r['error']:.2f} % "
            f"| {100 * r['light_lost']:.2f} % |"
        )
    if args.json:
        args.json.write_text(json.dumps({"counts": rows, "thresholds": sweep}, indent=1))
    if args.plot:
        plot(rows, args.plot)


if __name__ == "__main__":
    main()
