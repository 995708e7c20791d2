"""Render one scene with Lucent, Workbench and EEVEE in one process; print medians and ratios.

Every engine renders the same scene at the same resolution with the same number of AA
samples; each render is one `bpy.ops.render.render()` call timed by wall clock. The first
render of an engine in the process is its *cold* time (shader compiles, first allocations;
the first engine of the process also creates Blender's render GPU context), the median of
the following `--runs` renders is its *warm* time.

    python scripts/benchmark.py [--size 960x540] [--samples 8] [--runs 7]
                                [--engines lucent,workbench,eevee] [--scene plain|demo]
                                [--json out.json] [--save DIR]

Scenes: `plain` (default) is the demo scene (lucent.demo_scene.build_demo_scene) with every
material turned into a plain-colour Lambert surface (a Diffuse BSDF, roughness 0, of the
material's base colour; the ground's checker texture is dropped and each material's viewport
colour set to the same colour, which is what Workbench shows). `demo` is the demo scene as
built, textured ground and Principled BSDFs included.

Leave LUCENT_STATS unset for timing runs: with it set, Lucent synchronises every pass.
"""

import argparse
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bpy  # noqa: E402
from lucent_dev import load_lucent  # noqa: E402

ENGINES = {"lucent": "LUCENT", "workbench": "BLENDER_WORKBENCH", "eevee": "BLENDER_EEVEE"}
LABELS = {"lucent": "Lucent", "workbench": "Workbench", "eevee": "EEVEE"}


def parse_size(text):
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size {text!r}: expected WxH, e.g. 960x540") from None
    if width < 1 or height < 1:
        raise argparse.ArgumentTypeError(f"--size {text!r}: both sides must be positive")
    return width, height


def parse_engines(text):
    names = [n.strip().lower() for n in text.split(",") if n.strip()]
    unknown = [n for n in names if n not in ENGINES]
    if unknown or not names:
        raise argparse.ArgumentTypeError(
            f"--engines {text!r}: choose from {', '.join(ENGINES)} (comma-separated)"
        )
    return list(dict.fromkeys(names))


def plain_lambert(scene):
    """Every material to a Diffuse BSDF of its base colour (no textures)."""
    for material in bpy.data.materials:
        tree = material.node_tree
        principled = tree.nodes.get("Principled BSDF")
        if principled is None:
            continue
        color = tuple(principled.inputs["Base Color"].default_value)
        for node in [n for n in tree.nodes if n.type == "TEX_IMAGE"]:
            tree.nodes.remove(node)
        tree.nodes.remove(principled)
        diffuse = tree.nodes.new("ShaderNodeBsdfDiffuse")
        diffuse.inputs["Color"].default_value = color
        diffuse.inputs["Roughness"].default_value = 0.0
        output = tree.nodes["Material Output"]
        tree.links.new(diffuse.outputs["BSDF"], output.inputs["Surface"])
        material.diffuse_color = color
    for image in list(bpy.data.images):
        if image.users == 0:
            bpy.data.images.remove(image)
    bpy.context.view_layer.update()
    return scene


def build_scene(kind, width, height, samples):
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    if kind == "plain":
        plain_lambert(scene)
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.use_border = False
    scene.render.film_transparent = False
    scene.lucent.aa_samples = samples
    scene.display.render_aa = str(samples)
    scene.eevee.taa_render_samples = samples
    return scene


def render_once(scene):
    start = time.perf_counter()
    bpy.ops.render.render()
    return time.perf_counter() - start


def bench_engine(scene, name, runs, save_dir=None):
    scene.render.engine = ENGINES[name]
    try:
        cold = render_once(scene)
        warm = [render_once(scene) for _ in range(runs)]
    except RuntimeError as exc:
        raise SystemExit(f"{LABELS[name]} render failed: {exc}") from exc
    if save_dir is not None:
        save_dir.mkdir(parents=True, exist_ok=True)
        path = save_dir / f"bench_{name}.png"
        bpy.data.images["Render Result"].save_render(str(path), scene=scene)
    result = {
        "engine": ENGINES[name],
        "cold_s": cold,
        "warm_s": warm,
        "warm_median_s": statistics.median(warm) if warm else None,
        "warm_min_s": min(warm) if warm else None,
        "warm_max_s": max(warm) if warm else None,
    }
    warm_text = (
        f"warm median {result['warm_median_s']:.3f} s "
        f"(min {result['warm_min_s']:.3f}, max {result['warm_max_s']:.3f}, n={runs})"
        if warm
        else "no warm runs"
    )
    print(f"{LABELS[name]:>9}: cold {cold:.3f} s | {warm_text}", flush=True)
    return result


def ratios(results):
    out = {}
    lucent = results.get("lucent")
    if lucent is None:
        return out
    for other in ("workbench", "eevee"):
        ref = results.get(other)
        if ref is None:
            continue
        key = f"lucent/{other}"
        out[key] = {"cold": lucent["cold_s"] / ref["cold_s"]}
        if lucent["warm_median_s"] and ref["warm_median_s"]:
            out[key]["warm"] = lucent["warm_median_s"] / ref["warm_median_s"]
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=parse_size, default=(960, 540), help="WxH (960x540)")
    parser.add_argument("--samples", type=int, default=8, help="AA samples per engine (8)")
    parser.add_argument(
        "--runs", type=int, default=7, help="warm renders per engine after the cold one (7)"
    )
    parser.add_argument(
        "--engines",
        type=parse_engines,
        default=list(ENGINES),
        help="comma-separated, in render order (lucent,workbench,eevee)",
    )
    parser.add_argument("--scene", choices=["plain", "demo"], default="plain")
    parser.add_argument("--json", help="write the results to this JSON file")
    parser.add_argument("--save", help="save each engine's last render as DIR/bench_ENGINE.png")
    args = parser.parse_args(argv)
    if args.samples < 1:
        parser.error("--samples must be at least 1")
    if str(args.samples) not in {"1", "5", "8", "11", "16", "32"} and "workbench" in args.engines:
        parser.error("Workbench renders 1, 5, 8, 11, 16 or 32 AA samples only")
    if args.runs < 0:
        parser.error("--runs must be 0 or more")
    if os.environ.get("LUCENT_STATS"):
        print("note: LUCENT_STATS is set, so Lucent synchronises every pass (slower)")

    load_lucent()
    width, height = args.size
    scene = build_scene(args.scene, width, height, args.samples)
    print(
        f"scene {args.scene!r} {width}x{height}, {args.samples} AA samples, "
        f"1 cold + {args.runs} warm renders per engine, order {','.join(args.engines)}; "
        f"Blender {bpy.app.version_string}, {os.cpu_count()} CPUs",
        flush=True,
    )
    save_dir = Path(args.save) if args.save else None
    results = {}
    started = time.perf_counter()
    for name in args.engines:
        results[name] = bench_engine(scene, name, args.runs, save_dir)
    total = time.perf_counter() - started

    table = ratios(results)
    for key, value in table.items():
        parts = [f"{k} {v:.3f}x" for k, v in value.items()]
        print(f"{key:>17}: " + ", ".join(parts))
    if "lucent/workbench" in table and "warm" in table["lucent/workbench"]:
        warm = table["lucent/workbench"]["warm"]
        verdict = "PASS" if warm <= 0.25 else "FAIL"
        print(f"target Lucent warm <= 0.25x Workbench warm: {warm:.3f}x {verdict}")
    print(f"benchmark took {total:.1f} s", flush=True)

    if args.json:
        record = {
            "scene": args.scene,
            "size": [width, height],
            "samples": args.samples,
            "runs": args.runs,
            "order": args.engines,
            "blender": bpy.app.version_string,
            "cpus": os.cpu_count(),
            "platform": platform.platform(),
            "results": results,
            "ratios": table,
            "benchmark_s": total,
        }
        Path(args.json).write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
