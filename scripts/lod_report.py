"""Levels of detail against their error (Object > Lucent Level of Detail; docs/BENCHMARKS.md
"Levels of detail"): scripts/instance_scaling.py's field of N monkeys with a decimated monkey
(Decimate, --ratio of its faces) as their lower detail, at several screen sizes: warm F12
frames at 960 x 540, 8 AA, the instances drawn at the lower detail, the triangles a sample,
Workbench in the same process, and each frame's error against the frame without levels of
detail (mean |difference| / its mean, RGB; the worst 1 % of pixels).

    .venv/bin/python scripts/lod_report.py [--instances 5000,20000] [--screen-sizes 0.05,0.1,0.2]
        [--ratio 0.1] [--runs 2]
"""

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402
from devkit.render_io import render_passes  # noqa: E402
from devkit.timing import warm_engine_seconds  # noqa: E402
from scripts.instance_scaling import build  # noqa: E402


def decimated(obj, ratio):
    """A new mesh: `obj`'s with a Decimate modifier (collapse, `ratio`) applied."""
    modifier = obj.modifiers.new("LOD", "DECIMATE")
    modifier.ratio = ratio
    depsgraph = bpy.context.evaluated_depsgraph_get()
    mesh = bpy.data.meshes.new_from_object(obj.evaluated_get(depsgraph))
    obj.modifiers.remove(modifier)
    return mesh


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", default="5000,20000")
    parser.add_argument("--screen-sizes", default="0.05,0.1,0.2")
    parser.add_argument("--ratio", type=float, default=0.1)
    parser.add_argument("--runs", type=int, default=2)
    args = parser.parse_args(argv)
    load_lucent()
    folder = Path(tempfile.mkdtemp(prefix="lucent_lod_"))
    stats_path = folder / "stats.jsonl"
    os.environ["LUCENT_STATS"] = str(stats_path)
    print(
        "| monkeys | Below Screen Size | warm frame | against Workbench | at lower detail | "
        "triangles a sample | error against no LOD (mean, worst 1 %) |"
    )
    print("|---|---|---|---|---|---|---|")
    for count in map(int, args.instances.split(",")):
        scene = build(count, (960, 540), 8, False)
        monkey = next(o for o in scene.objects if o.type == "MESH" and o.name.startswith("Suz"))
        low = decimated(monkey, args.ratio)
        workbench = warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs)
        scene.render.engine = "LUCENT"
        reference = None
        for share in [0.0, *map(float, args.screen_sizes.split(","))]:
            monkey.lucent.lod_mesh = low if share > 0.0 else None
            monkey.lucent.lod_screen_size = share
            seconds = warm_engine_seconds(scene, "LUCENT", args.runs)
            image = render_passes(scene, folder, f"lod_{share}")["Combined"][..., :3]
            stats = json.loads(stats_path.read_text().splitlines()[-1])
            if reference is None:
                reference = image
            relative = np.abs(image - reference).mean(axis=-1) / reference.mean()
            print(
                f"| {count} | {share if share else 'no LOD'} | {seconds:.3f} s | "
                f"{seconds / workbench:.2f}× ({workbench:.3f} s) | {stats['lower_detail']} | "
                f"{stats['triangles'] // stats['samples']:,} | {100 * relative.mean():.3f} %, "
                f"{100 * np.percentile(relative, 99):.2f} % |",
                flush=True,
            )


if __name__ == "__main__":
    main()
