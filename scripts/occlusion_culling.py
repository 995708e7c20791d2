"""What occlusion culling saves (docs/BENCHMARKS.md "Occlusion culling"): a street of N
monkeys (500 triangles each) behind a wall that hides most of them, a few in front, under a
sun; warm F12 frames at 960 x 540 and 8 AA samples: Lucent with occlusion culling on and off
(each with instancing on and off), Workbench and EEVEE in this process; the stats' occluders,
draws and instances culled.

    .venv/bin/python scripts/occlusion_culling.py [--instances 1000,5000] [--size 960x540]
        [--samples 8] [--runs 2] [--eevee-max 1000]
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

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from devkit.builders import (  # noqa: E402
    EEVEE,
    add_camera,
    add_collection_instances,
    add_cube,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
)
from devkit.load import load_lucent  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402


def build(count, size, samples, seed=1):
    scene = empty_scene(*size)
    add_plane(size=400.0, material=diffuse_material("Floor", (0.8, 0.8, 0.8)))
    add_cube(
        size=1.0,
        location=(0.0, 0.0, 4.0),
        scale=(40.0, 0.5, 8.0),
        material=diffuse_material("Wall"),
    )
    bpy.ops.mesh.primitive_monkey_add(size=1.0)
    monkey = bpy.context.active_object
    monkey.data.materials.append(diffuse_material("Monkey", (0.7, 0.4, 0.2)))
    rng = np.random.default_rng(seed)
    side = 2.0 * math.sqrt(count)  # about 4 m^2 a monkey, behind the wall
    transforms = [
        (
            (float(rng.uniform(-side / 2, side / 2)), float(rng.uniform(2.0, 2.0 + side)), 0.5),
            (0.0, 0.0, float(a)),
            (1.0, 1.0, 1.0),
        )
        for a in rng.uniform(0, 2 * math.pi, count)
    ]
    transforms += [
        ((-6.0 + 1.5 * i, -3.0, 0.5), (0.0, 0.0, 0.0), (1.0, 1.0, 1.0)) for i in range(9)
    ]
    add_collection_instances(monkey, transforms)
    add_light("SUN", energy=3.0, rotation=(0.6, 0.2, 0.4), use_shadow=False)
    add_camera(location=(0.0, -14.0, 2.0), rotation=(math.radians(84), 0, 0), lens=30.0)
    match_samples(scene, samples)
    bpy.context.view_layer.update()
    return scene


def _lucent(scene, runs, culling, instancing, stats_path):
    scene.lucent.use_occlusion_culling = culling
    scene.lucent.use_instancing = instancing
    seconds = warm_engine_seconds(scene, "LUCENT", runs)
    stats = json.loads(Path(stats_path).read_text().splitlines()[-1])
    return seconds, stats["occlusion"], stats["draw_calls"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--instances", type=lambda t: [int(v) for v in t.split(",")], default=[1000, 5000]
    )
    parser.add_argument(
        "--size", type=lambda t: tuple(int(v) for v in t.split("x")), default=(960, 540)
    )
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--runs", type=int, default=2)
    parser.add_argument("--eevee-max", type=int, default=1000)
    args = parser.parse_args(argv)
    stats_path = Path(tempfile.mkdtemp(prefix="lucent_occlusion_")) / "stats.jsonl"
    os.environ["LUCENT_STATS"] = str(stats_path)
    load_lucent()
    rows = []
    for count in args.instances:
        scene = build(count, args.size, args.samples)
        row = {"instances": count}
        for instancing in (True, False):
            for culling in (True, False):
                key = f"{'instanced' if instancing else 'per_object'}_{'culled' if culling else 'all'}"
                seconds, occlusion, draw_calls = _lucent(
                    scene, args.runs, culling, instancing, stats_path
                )
                row[key] = {
                    "s": round(seconds, 3),
                    "occlusion": occlusion,
                    "draw_calls": draw_calls,
                }
        row["workbench_s"] = round(warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs), 3)
        if count <= args.eevee_max:
            row["eevee_s"] = round(warm_engine_seconds(scene, EEVEE, args.runs), 3)
        print(json.dumps(row), flush=True)
        rows.append(row)
    print(
        "\n| instances | Lucent instanced, culled / all | one draw each, culled / all | Workbench | EEVEE |"
    )
    print("|---|---|---|---|---|")
    for row in rows:
        a, b = row["instanced_culled"]["s"], row["instanced_all"]["s"]
        c, d = row["per_object_culled"]["s"], row["per_object_all"]["s"]
        wb = row["workbench_s"]
        eevee = f"{row['eevee_s']:.3f} s" if "eevee_s" in row else "—"
        print(
            f"| {row['instances']} | {a:.3f} / {b:.3f} s ({a / wb:.2f}× / {b / wb:.2f}× WB) | "
            f"{c:.3f} / {d:.3f} s ({c / wb:.2f}× / {d / wb:.2f}×) | {wb:.3f} s | {eevee} |"
        )


if __name__ == "__main__":
    main()
