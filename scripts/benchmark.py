"""Render one scene with Lucent, Workbench and EEVEE in one process; print medians and ratios.

Every engine renders the same scene at the same resolution with the same number of AA
samples; each render is one `bpy.ops.render.render()` call timed by wall clock.

- cold: the first render of each engine in this process (shader compiles, first
  allocations), engines in `--engines` order; the first one also creates Blender's render
  GPU context.
- warm: then `--runs` rounds, each rendering every engine once (round-robin, so a change
  in machine load during the benchmark hits every engine alike; EEVEE, seconds per render,
  takes part in the first `--eevee-runs` rounds only); the median per engine.
  `--no-interleave` renders each engine's warm runs back to back instead.

    python scripts/benchmark.py [--size 960x540] [--samples 8] [--runs 9] [--eevee-runs 3]
                                [--engines lucent,workbench,eevee] [--scene plain|demo]
                                [--no-interleave] [--no-shader-cache] [--json out.json]
                                [--save DIR] [--lucent-root DIR]

Scenes: `plain` (default) is the demo scene (lucent.demo_scene.build_demo_scene) with every
material turned into a plain-colour Lambert surface: a Diffuse BSDF (roughness 0) of the
material's base colour, the ground's checker texture dropped, and the viewport colour set to
the same colour, which is what Workbench shows. `demo` is the demo scene as built (textured
ground, Principled BSDFs). Lights, camera and world are the demo scene's. Workbench and EEVEE
keep their default settings apart from the sample count. The lights cast no shadows unless
`--shadows` is given: a plain Lambert frame, as Workbench draws by default (its shadows are
off); with `--shadows` Lucent draws its default shadow maps (2048, PCF) for all three lights.

Cold times depend on Mesa's on-disk shader cache (~/.cache/mesa_shader_cache), which keeps
compiled shaders between processes: `--no-shader-cache` turns it off for this run, so the
cold renders compile everything as on a fresh machine.

Other processes on the machine distort the timings: the benchmark reports how much CPU they
used while it ran. Leave LUCENT_STATS unset for timing runs: with it, Lucent synchronises
every pass.
"""

import argparse
import importlib.util
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

sys.path[:0] = [str(Path(__file__).resolve().parent.parent), str(Path(__file__).resolve().parent)]

import bpy  # noqa: E402

from devkit.builders import EEVEE  # noqa: E402
from devkit.load import load_lucent, register_until_exit  # noqa: E402
from devkit.timing import WORKBENCH_SAMPLES, match_samples  # noqa: E402

ENGINES = {"lucent": "LUCENT", "workbench": "BLENDER_WORKBENCH", "eevee": EEVEE}
LABELS = {"lucent": "Lucent", "workbench": "Workbench", "eevee": "EEVEE"}
TARGET_VS_WORKBENCH = 0.25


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


def load_lucent_from(root):
    """Like devkit.load.load_lucent, from another source tree (e.g. a scratch copy)."""
    root = Path(root).resolve()
    init = root / "addon" / "__init__.py"
    if not init.is_file():
        raise SystemExit(f"--lucent-root {root}: no addon/__init__.py there")
    spec = importlib.util.spec_from_file_location(
        "lucent", init, submodule_search_locations=[str(root / "addon")]
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules["lucent"] = module
    spec.loader.exec_module(module)
    register_until_exit(module)
    return module


def plain_lambert(scene):
    """Every Principled material to a Diffuse BSDF of its base colour (no textures)."""
    for material in bpy.data.materials:
        tree = material.node_tree
        principled = tree.nodes.get("Principled BSDF") if tree is not None else None
        if principled is None:
            continue
        color = tuple(principled.inputs["Base Color"].default_value)
        for node in [n for n in tree.nodes if n.type == "TEX_IMAGE"]:
            tree.nodes.remove(node)
        tree.nodes.remove(principled)
        diffuse = tree.nodes.new("ShaderNodeBsdfDiffuse")
        diffuse.inputs["Color"].default_value = color
        diffuse.inputs["Roughness"].default_value = 0.0
        tree.links.new(diffuse.outputs["BSDF"], tree.nodes["Material Output"].inputs["Surface"])
        material.diffuse_color = color
    for image in list(bpy.data.images):
        if image.users == 0:
            bpy.data.images.remove(image)
    bpy.context.view_layer.update()
    return scene


def build_scene(kind, width, height, samples, shadows=False):
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    if kind == "plain":
        plain_lambert(scene)
    for light in bpy.data.lights:
        light.use_shadow = shadows
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.use_border = False
    scene.render.film_transparent = False
    match_samples(scene, samples)
    return scene


class CpuMonitor:
    """CPU time used by other processes while the benchmark runs (Linux /proc/stat)."""

    def __init__(self):
        self.start = self._sample()

    @staticmethod
    def _sample():
        try:
            with open("/proc/stat", encoding="ascii") as f:
                fields = [int(v) for v in f.readline().split()[1:]]
        except (OSError, ValueError):
            return None
        tick = os.sysconf("SC_CLK_TCK")
        busy = sum(fields[:3]) + sum(fields[5:8])  # user nice system irq softirq steal
        own = os.times()
        return busy / tick, own.user + own.system, time.perf_counter()

    def other_load(self):
        """Average number of CPUs kept busy by other processes, or None."""
        end = self._sample()
        if self.start is None or end is None:
            return None
        busy, own, wall = (e - s for e, s in zip(end, self.start, strict=True))
        return max(0.0, busy - own) / wall if wall > 0 else None


def render_once(scene, name):
    scene.render.engine = ENGINES[name]
    start = time.perf_counter()
    try:
        bpy.ops.render.render()
    except RuntimeError as exc:
        raise SystemExit(f"{LABELS[name]} render failed: {exc}") from exc
    return time.perf_counter() - start


def summarise(name, cold, warm):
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
        f"(min {result['warm_min_s']:.3f}, max {result['warm_max_s']:.3f}, n={len(warm)})"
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
        "--runs", type=int, default=9, help="warm renders per engine after the cold one (9)"
    )
    parser.add_argument(
        "--eevee-runs",
        type=int,
        default=3,
        help="warm renders for EEVEE, which takes seconds each (3; at most --runs)",
    )
    parser.add_argument(
        "--engines",
        type=parse_engines,
        default=list(ENGINES),
        help="comma-separated, in render order (lucent,workbench,eevee)",
    )
    parser.add_argument("--scene", choices=["plain", "demo"], default="plain")
    parser.add_argument("--shadows", action="store_true", help="lights cast shadows")
    parser.add_argument(
        "--no-interleave",
        dest="interleave",
        action="store_false",
        help="render each engine's warm runs back to back, not round-robin",
    )
    parser.add_argument("--json", help="write the results to this JSON file")
    parser.add_argument("--save", help="save each engine's last render as DIR/bench_ENGINE.png")
    parser.add_argument("--lucent-root", help="load Lucent from this source tree instead")
    parser.add_argument(
        "--no-shader-cache",
        action="store_true",
        help="disable Mesa's on-disk shader cache (MESA_SHADER_CACHE_DISABLE), so cold "
        "renders compile every shader from scratch",
    )
    args = parser.parse_args(argv)
    if args.samples < 1:
        parser.error("--samples must be at least 1")
    if "workbench" in args.engines and args.samples not in WORKBENCH_SAMPLES:
        parser.error(f"Workbench renders {sorted(WORKBENCH_SAMPLES)} AA samples only")
    if args.runs < 0 or args.eevee_runs < 0:
        parser.error("--runs and --eevee-runs must be 0 or more")
    if os.environ.get("LUCENT_STATS"):
        print("note: LUCENT_STATS is set, so Lucent synchronises every pass (slower)")
    if args.no_shader_cache:
        # Read by Mesa when the first render creates the GPU context, i.e. after this line.
        os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"

    if args.lucent_root:
        load_lucent_from(args.lucent_root)
    else:
        load_lucent()
    width, height = args.size
    scene = build_scene(args.scene, width, height, args.samples, args.shadows)
    eevee_text = (
        f" ({min(args.runs, args.eevee_runs)} for EEVEE)" if "eevee" in args.engines else ""
    )
    print(
        f"scene {args.scene!r} {width}x{height}, {args.samples} AA samples, 1 cold + "
        f"{args.runs} warm renders per engine{eevee_text} "
        f"({'round-robin' if args.interleave else 'back to back'}), "
        f"order {','.join(args.engines)}; Blender {bpy.app.version_string}, "
        f"{os.cpu_count()} CPUs; Mesa shader cache "
        f"{'off' if os.environ.get('MESA_SHADER_CACHE_DISABLE') else 'on'}",
        flush=True,
    )
    monitor = CpuMonitor()
    started = time.perf_counter()
    runs = {n: min(args.runs, args.eevee_runs) if n == "eevee" else args.runs for n in args.engines}
    cold = {name: render_once(scene, name) for name in args.engines}
    warm = {name: [] for name in args.engines}
    if args.interleave:
        for r in range(args.runs):
            for name in args.engines:
                if r < runs[name]:
                    warm[name].append(render_once(scene, name))
    else:
        for name in args.engines:
            warm[name] = [render_once(scene, name) for _ in range(runs[name])]
    total = time.perf_counter() - started
    other_load = monitor.other_load()

    results = {name: summarise(name, cold[name], warm[name]) for name in args.engines}
    table = ratios(results)
    for key, value in table.items():
        print(f"{key:>17}: " + ", ".join(f"{k} {v:.3f}x" for k, v in value.items()))
    verdict = None
    if "lucent/workbench" in table and "warm" in table["lucent/workbench"]:
        ratio = table["lucent/workbench"]["warm"]
        verdict = "PASS" if ratio <= TARGET_VS_WORKBENCH else "FAIL"
        print(
            f"target Lucent warm <= {TARGET_VS_WORKBENCH}x Workbench warm: {ratio:.3f}x {verdict}"
        )
    load_text = f"{other_load:.2f} CPUs" if other_load is not None else "unknown"
    print(f"benchmark took {total:.1f} s; other processes kept {load_text} busy meanwhile")
    if other_load is not None and other_load > 0.2:
        print("warning: the machine was not idle, the timings are inflated", flush=True)

    if args.save:
        folder = Path(args.save)
        folder.mkdir(parents=True, exist_ok=True)
        for name in args.engines:
            render_once(scene, name)
            path = folder / f"bench_{name}.png"
            bpy.data.images["Render Result"].save_render(str(path), scene=scene)
            print(f"saved {path}")

    if args.json:
        record = {
            "scene": args.scene,
            "size": [width, height],
            "samples": args.samples,
            "runs": args.runs,
            "eevee_runs": min(args.runs, args.eevee_runs),
            "interleave": args.interleave,
            "order": args.engines,
            "lucent_root": args.lucent_root,
            "mesa_shader_cache": not os.environ.get("MESA_SHADER_CACHE_DISABLE"),
            "blender": bpy.app.version_string,
            "cpus": os.cpu_count(),
            "platform": platform.platform(),
            "other_processes_cpus": other_load,
            "results": results,
            "ratios": table,
            "target_vs_workbench": TARGET_VS_WORKBENCH,
            "verdict": verdict,
            "benchmark_s": total,
        }
        Path(args.json).write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
