"""A textured glTF model (shared assets) rendered warm by Lucent and EEVEE in one process,
with Lucent's snapshot time from its stats; and the first frame against Cycles'.

    .venv/bin/python scripts/bench_textured.py [--model LightsPunctualLamp] [--size 960x540]
        [--runs 5] [--lucent-root DIR] [--cycles-samples 16]
"""

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

import bpy  # noqa: E402

from devkit.builders import EEVEE, add_camera, add_light, look_at_rotation  # noqa: E402
from devkit.load import load_lucent  # noqa: E402

ASSETS = ROOT.parent / "shared" / "assets"


def build(model, size):
    bpy.ops.wm.read_homefile(use_empty=True)
    folder = ASSETS / model
    path = next(p for p in folder.iterdir() if p.suffix in (".gltf", ".glb"))
    bpy.ops.import_scene.gltf(filepath=str(path))
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.view_settings.view_transform = "Standard"
    objects = [o for o in scene.objects if o.type == "MESH"]
    lo = [
        min(min((o.matrix_world @ v.co)[k] for v in o.data.vertices) for o in objects)
        for k in range(3)
    ]
    hi = [
        max(max((o.matrix_world @ v.co)[k] for v in o.data.vertices) for o in objects)
        for k in range(3)
    ]
    centre = [(a + b) / 2 for a, b in zip(lo, hi, strict=True)]
    extent = max(b - a for a, b in zip(lo, hi, strict=True))
    eye = (centre[0] + 1.2 * extent, centre[1] - 1.6 * extent, centre[2] + 0.8 * extent)
    add_camera(location=eye, rotation=look_at_rotation(eye, centre))
    add_light("SUN", energy=3.0, rotation=(0.7, 0.2, 0.5))
    return scene


def timed_render(scene, engine):
    scene.render.engine = engine
    start = time.perf_counter()
    bpy.ops.render.render()
    return time.perf_counter() - start


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="LightsPunctualLamp")
    parser.add_argument("--size", default="960x540")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--cycles-samples", type=int, default=16)
    parser.add_argument("--lucent-root")
    args = parser.parse_args(argv)
    size = tuple(int(v) for v in args.size.split("x"))
    if args.lucent_root:
        from benchmark import load_lucent_from

        load_lucent_from(args.lucent_root)
    else:
        load_lucent()
    scene = build(args.model, size)
    scene.eevee.taa_render_samples = 8
    scene.cycles.samples = args.cycles_samples
    scene.cycles.device = "CPU"
    with tempfile.TemporaryDirectory() as tmp:
        stats = Path(tmp) / "stats.jsonl"
        os.environ["LUCENT_STATS"] = str(stats)
        lucent_cold = timed_render(scene, "LUCENT")
        lucent = [timed_render(scene, "LUCENT") for _ in range(args.runs)]
        records = [json.loads(line) for line in stats.read_text().splitlines()]
        del os.environ["LUCENT_STATS"]
    snapshot = [next(p["ms"] for p in r["passes"] if p["name"] == "snapshot") for r in records]
    eevee_cold = timed_render(scene, EEVEE)
    eevee = [timed_render(scene, EEVEE) for _ in range(2)]
    cycles = timed_render(scene, "CYCLES")
    warm_l, warm_e = statistics.median(lucent), statistics.median(eevee)
    print(
        f"{args.model} {size[0]}x{size[1]}: Lucent cold {lucent_cold:.2f} s, warm {warm_l:.3f} s "
        f"(snapshot {statistics.median(snapshot[1:]):.0f} ms warm, {snapshot[0]:.0f} ms cold); "
        f"EEVEE cold {eevee_cold:.2f} s, warm {warm_e:.2f} s; Cycles ({args.cycles_samples} spp) "
        f"first {cycles:.2f} s | Lucent/EEVEE warm {warm_l / warm_e:.3f}x, "
        f"Lucent cold/Cycles {lucent_cold / cycles:.3f}x"
    )


if __name__ == "__main__":
    main(sys.argv[1:])
