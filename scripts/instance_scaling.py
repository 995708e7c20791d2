"""Cost against the count of instances (docs/BENCHMARKS.md "Instances"): N collection
instances of a monkey (500 triangles) scattered on a floor under a sun and a point light,
warm F12 frames at 960 x 540 and 8 AA samples, Lucent instanced and with one draw per
instance, Workbench and EEVEE in this process; --shadows lets the lights cast shadows.

    .venv/bin/python scripts/instance_scaling.py [--instances 1,100,1000,5000,20000]
        [--size 960x540] [--samples 8] [--runs 2] [--eevee-max 5000] [--single-max N]
        [--shadows]
        [--json out.json]
"""

import argparse
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from devkit.builders import (  # noqa: E402
    EEVEE,
    add_camera,
    add_collection_instances,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
)
from devkit.load import load_lucent  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402


def build(count, size, samples, shadows, seed=1):
    scene = empty_scene(*size)
    add_plane(size=120.0, material=diffuse_material("Floor", (0.8, 0.8, 0.8)))
    bpy.ops.mesh.primitive_monkey_add(size=1.0)
    monkey = bpy.context.active_object
    monkey.data.materials.append(diffuse_material("Monkey", (0.7, 0.4, 0.2)))
    rng = np.random.default_rng(seed)
    side = 2.0 * math.sqrt(count)  # about 4 m^2 a monkey
    transforms = [
        ((*rng.uniform(-side / 2, side / 2, 2), 0.5), (0.0, 0.0, float(a)), (1.0, 1.0, 1.0))
        for a in rng.uniform(0, 2 * math.pi, count)
    ]
    add_collection_instances(monkey, transforms)
    add_light("SUN", energy=3.0, rotation=(0.6, 0.2, 0.4), use_shadow=shadows)
    add_light("POINT", energy=2000.0, location=(2.0, -2.0, 8.0), use_shadow=shadows)
    distance = max(8.0, 0.9 * side)
    add_camera(location=(0.0, -distance, 0.7 * distance), rotation=(math.radians(55), 0, 0))
    match_samples(scene, samples)
    bpy.context.view_layer.update()
    return scene


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--instances",
        type=lambda t: [int(v) for v in t.split(",")],
        default=[1, 100, 1000, 5000, 20000],
    )
    parser.add_argument(
        "--size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(960, 540)
    )
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--runs", type=int, default=2)
    parser.add_argument("--eevee-max", type=int, default=5000)
    parser.add_argument(
        "--single-max", type=int, default=1 << 30, help="one draw each up to this count only"
    )
    parser.add_argument("--shadows", action="store_true")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    load_lucent()
    rows = []
    for count in args.instances:
        scene = build(count, args.size, args.samples, args.shadows)
        row = {"instances": count, "shadows": args.shadows}
        row["lucent_s"] = warm_engine_seconds(scene, "LUCENT", args.runs)
        if count <= args.single_max:
            scene.lucent.use_instancing = False
            row["lucent_single_s"] = warm_engine_seconds(scene, "LUCENT", args.runs)
        row["workbench_s"] = warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs)
        if count <= args.eevee_max:
            row["eevee_s"] = warm_engine_seconds(scene, EEVEE, 1)
        rows.append(row)
        print(json.dumps(row), flush=True)
    print("\n| instances | Lucent | one draw each | Workbench | EEVEE | Lucent / Workbench |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        eevee = f"{r['eevee_s']:.3f} s" if "eevee_s" in r else "–"
        single = f"{r['lucent_single_s']:.3f} s" if "lucent_single_s" in r else "–"
        print(
            f"| {r['instances']} | {r['lucent_s']:.3f} s | {single} "
            f"| {r['workbench_s']:.3f} s | {eevee} | {r['lucent_s'] / r['workbench_s']:.2f}× |"
        )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
