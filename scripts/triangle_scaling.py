"""Cost against the count of triangles (docs/LIGHTS.md "Triangles"): one UV sphere of about
N triangles on a floor under a sun and a point light without shadows, warm F12 frames at
960 x 540 and 8 AA samples, Lucent, Workbench and EEVEE in this process.

    .venv/bin/python scripts/triangle_scaling.py [--triangles 10000,100000,1000000,2000000]
        [--size 960x540] [--samples 8] [--runs 2] [--eevee-max 2000000] [--json out.json]
"""

import argparse
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402

from devkit.builders import (  # noqa: E402
    EEVEE,
    add_camera,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    empty_scene,
)
from devkit.load import load_lucent  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402


def build(triangles, size, samples):
    scene = empty_scene(*size)
    add_plane(size=20.0, material=diffuse_material("Floor", (0.8, 0.8, 0.8)))
    rings = max(4, round(math.sqrt(triangles / 4.0)))  # about 2 x segments x rings triangles
    sphere = add_sphere(
        radius=2.0,
        segments=2 * rings,
        rings=rings,
        location=(0, 0, 2),
        material=diffuse_material("S"),
    )
    add_light("SUN", energy=3.0, rotation=(0.6, 0.2, 0.4), use_shadow=False)
    add_light("POINT", energy=1000.0, location=(3.0, -3.0, 6.0), use_shadow=False)
    add_camera(location=(0.0, -12.0, 7.0), rotation=(math.radians(65), 0, 0))
    match_samples(scene, samples)
    bpy.context.view_layer.update()
    sphere.data.calc_loop_triangles()
    return scene, len(sphere.data.loop_triangles)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--triangles",
        type=lambda t: [int(v) for v in t.split(",")],
        default=[10_000, 100_000, 1_000_000, 2_000_000],
    )
    parser.add_argument(
        "--size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(960, 540)
    )
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--runs", type=int, default=2)
    parser.add_argument("--eevee-max", type=int, default=2_000_000)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    load_lucent()
    rows = []
    for target in args.triangles:
        scene, triangles = build(target, args.size, args.samples)
        row = {"triangles": triangles}
        row["lucent_s"] = warm_engine_seconds(scene, "LUCENT", args.runs)
        row["workbench_s"] = warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs)
        if target <= args.eevee_max:
            row["eevee_s"] = warm_engine_seconds(scene, EEVEE, 1)
        rows.append(row)
        print(json.dumps(row), flush=True)
    print("\n| triangles | Lucent | Workbench | EEVEE | Lucent / Workbench | Lucent / EEVEE |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        eevee = r.get("eevee_s")
        eevee_s = f"{eevee:.3f} s" if eevee else "–"
        eevee_ratio = f"{r['lucent_s'] / eevee:.2f}×" if eevee else "–"
        print(
            f"| {r['triangles']} | {r['lucent_s']:.3f} s | {r['workbench_s']:.3f} s "
            f"| {eevee_s} | {r['lucent_s'] / r['workbench_s']:.2f}× | {eevee_ratio} |"
        )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
