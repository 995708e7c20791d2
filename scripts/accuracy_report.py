"""Lucent's accuracy against Cycles and EEVEE, measured at a larger size than the tests.

    .venv/bin/python scripts/accuracy_report.py            # 320x180, the docs/ACCURACY.md figures
    .venv/bin/python scripts/accuracy_report.py --quick    # the tests' sizes and sample counts

Renders the scenes of blend_tests/test_cycles_agreement.py and test_camera_framing.py and
prints Markdown tables:
1. direct light, pixel centres: Lucent (aa_samples 1) vs Cycles (0.01 px Gaussian filter,
   max bounces 0), relative error on lit pixels away from edges, per light type and world;
2. the same with the default 8 AA samples vs Cycles' Blackman-Harris filter, and EEVEE vs
   Cycles on the same scene and pixels for reference;
3. other light settings (hard falloff, sun angle) and known approximations: a spot with a
   radius, and an area light on its axis;
4. silhouettes: Lucent vs EEVEE for every camera case, at twice the tests' size.
"""

import argparse
import math
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

load_lucent()

from devkit import comparison_scene as agreement  # noqa: E402
from devkit import framing_scene as framing  # noqa: E402
from devkit.builders import (  # noqa: E402
    EEVEE,
    add_camera,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
)
from devkit.render_io import render_passes  # noqa: E402

FULL = {
    "size": (320, 180),
    # Cycles spp at pixel centres where its light sampling is noisy (the others use 1).
    "point_samples": {"point_soft": 512},
    "world_samples": 512,
    "filter_samples": 512,  # Cycles spp with its Blackman-Harris filter
    "eevee_samples": 64,
    "framing_scale": 2,
}
QUICK = {
    "size": agreement.SIZE,
    "point_samples": {"point_soft": 64},
    "world_samples": 64,
    "filter_samples": 64,
    "eevee_samples": 16,
    "framing_scale": 1,
}


# Blender logs every render to stdout; the report goes to the original stdout, the log to
# /dev/null (see main).
REPORT = sys.stdout


def say(text=""):
    print(text, file=REPORT, flush=True)


def percent(stats) -> str:
    return " | ".join(f"{100.0 * stats[k]:.3f}" for k in ("mean", "p95", "max"))


def table(title, header, rows):
    say(f"\n### {title}\n")
    say("| " + " | ".join(header) + " |")
    say("|" + "---|" * len(header))
    for row in rows:
        say("| " + " | ".join(str(c) for c in row) + " |")


def cycles_point_samples(case, config):
    return config["point_samples"].get(case, agreement.LIGHT_CASES[case][1])


def render_eevee(folder, samples, **scene_kw):
    scene = agreement.build_scene(EEVEE, **scene_kw)
    scene.eevee.taa_render_samples = samples
    return render_passes(scene, folder, "eevee")


def lighting_tables(folder, config):
    size = config["size"]
    cases = {name: {"light": light} for name, (light, _) in agreement.LIGHT_CASES.items()}
    cases["world"] = {"world": agreement.WORLD, "objects": "sphere"}
    centre_rows, filter_rows = [], []
    for name, scene_kw in cases.items():
        samples = config["world_samples"] if name == "world" else cycles_point_samples(name, config)
        t = time.perf_counter()
        cycles = agreement.render_cycles(folder, samples, size=size, **scene_kw)
        mask = agreement.comparison_mask(
            cycles["Combined"], cycles["Depth"], agreement.normal_pass(cycles)
        )
        lucent = agreement.render_lucent(folder, aa_samples=1, size=size, **scene_kw)
        stats = agreement.relative_error_stats(lucent["Combined"], cycles["Combined"], mask)
        centre_rows.append((name, samples, stats["pixels"], percent(stats)))

        cycles_bh = agreement.render_cycles(
            folder, config["filter_samples"], "BLACKMAN_HARRIS", size=size, **scene_kw
        )
        lucent8 = agreement.render_lucent(folder, aa_samples=8, size=size, **scene_kw)
        eevee = render_eevee(folder, config["eevee_samples"], size=size, **scene_kw)
        s8 = agreement.relative_error_stats(lucent8["Combined"], cycles_bh["Combined"], mask)
        se = agreement.relative_error_stats(eevee["Combined"], cycles_bh["Combined"], mask)
        filter_rows.append((name, percent(s8), percent(se)))
        print(f"  {name}: {time.perf_counter() - t:.1f} s", file=sys.stderr)

    table(
        f"Direct light at pixel centres, {size[0]}x{size[1]}: Lucent aa_samples 1 vs Cycles "
        "(Gaussian 0.01 px, max bounces 0); relative error in %",
        ["case", "Cycles spp", "pixels", "mean", "p95", "max"],
        centre_rows,
    )
    table(
        f"Filtered, {size[0]}x{size[1]}: vs Cycles Blackman-Harris 1.5 px at "
        f"{config['filter_samples']} spp; Lucent 8 AA samples, EEVEE "
        f"{config['eevee_samples']} samples; relative error in %",
        ["case", "Lucent mean", "Lucent p95", "Lucent max", "EEVEE mean", "EEVEE p95", "EEVEE max"],
        filter_rows,
    )


def spot_radius_rows(folder, config):
    size = config["size"]
    rows = []
    for radius in (0.05, 0.2):
        light = {**agreement.LIGHT_CASES["spot"][0], "shadow_soft_size": radius}
        cycles = agreement.render_cycles(folder, config["world_samples"], light=light, size=size)
        mask = agreement.comparison_mask(
            cycles["Combined"], cycles["Depth"], agreement.normal_pass(cycles)
        )
        lucent = agreement.render_lucent(folder, aa_samples=1, light=light, size=size)
        stats = agreement.relative_error_stats(lucent["Combined"], cycles["Combined"], mask)
        rows.append((f"spot, radius {radius} m", percent(stats)))
    return rows


def other_light_rows(folder, config):
    """Light settings the tests leave out: a hard-falloff sphere light, suns with an angle."""
    size = config["size"]
    point = agreement.LIGHT_CASES["point_soft"][0]
    sun = agreement.LIGHT_CASES["sun"][0]
    cases = {
        "point, radius 0.25 m, soft falloff off": {**point, "use_soft_falloff": False},
        "sun, default angle (0.526 deg)": {k: v for k, v in sun.items() if k != "angle"},
        "sun, angle 10 deg": {**sun, "angle": math.radians(10.0)},
    }
    rows = []
    for name, light in cases.items():
        cycles = agreement.render_cycles(folder, config["world_samples"], light=light, size=size)
        mask = agreement.comparison_mask(
            cycles["Combined"], cycles["Depth"], agreement.normal_pass(cycles)
        )
        lucent = agreement.render_lucent(folder, aa_samples=1, light=light, size=size)
        stats = agreement.relative_error_stats(lucent["Combined"], cycles["Combined"], mask)
        rows.append((name, percent(stats)))
    return rows


def area_light_ratio(folder, ratio, samples):
    """Lucent / Cycles at the point under a square area light of side `ratio` m at 1 m."""
    values = {}
    for engine in ("CYCLES", "LUCENT"):
        scene = empty_scene(8, 8, engine=engine)
        add_plane(size=20.0, material=diffuse_material("Ground"))
        add_camera(location=(0.0, 0.0, 5.0), ortho_scale=0.04)
        light = add_light("AREA", 100.0, (0.0, 0.0, 1.0), size=ratio)
        light.data.use_shadow = False
        light.visible_camera = False  # the camera looks through the light at the ground
        if engine == "CYCLES":
            agreement.setup_cycles(scene, samples)
        else:
            scene.lucent.aa_samples = 1
        values[engine] = render_passes(scene, folder, engine.lower())["Combined"][..., :3].mean()
    return values["LUCENT"] / values["CYCLES"]


def area_rows(folder, config):
    rows = []
    for ratio in (0.1, 0.5, 1.0):
        n = 2000
        x = (np.arange(n) + 0.5) / n * ratio - ratio / 2
        xx, yy = np.meshgrid(x, x)
        exact = ratio * ratio / ((1.0 / (1.0 + xx**2 + yy**2) ** 2).mean() * ratio * ratio)
        measured = area_light_ratio(folder, ratio, 4 * config["world_samples"])
        rows.append((f"square area light, a/h = {ratio}", f"{measured:.4f}", f"{exact:.4f}"))
    return rows


def coverage_centroid(alpha) -> np.ndarray:
    yy, xx = np.indices(alpha.shape)
    return np.array([(xx * alpha).sum(), (yy * alpha).sum()]) / alpha.sum()


def framing_rows(folder, config):
    k = config["framing_scale"]
    rows = []
    for case, (width, height, camera, render) in framing.CASES.items():
        w, h = width * k, height * k
        alphas = {}
        for engine, aa in ((EEVEE, None), ("LUCENT", 1), ("LUCENT", 8)):
            scene = framing.build_scene(engine, w, h, camera, render)
            if aa is not None:
                scene.lucent.aa_samples = aa
            alphas[engine, aa] = render_passes(scene, folder, "framing")["Combined"][..., 3]
        eevee = alphas[EEVEE, None]
        m = framing.silhouette_metrics(alphas["LUCENT", 1], eevee)
        # Coverage centroids of the whole frame: EEVEE's filtered alpha against Lucent's 8 AA.
        coverage_shift = np.linalg.norm(
            coverage_centroid(alphas["LUCENT", 8]) - coverage_centroid(eevee)
        )
        rows.append(
            (
                case,
                f"{eevee.shape[1]}x{eevee.shape[0]}",
                m["differing"],
                m["outside_band"],
                m["shapes"],
                f"{m['centroid_shift']:.3f}",
                f"{m['mean_displacement']:.3f}",
                f"{coverage_shift:.3f}",
            )
        )
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the tests' sizes and samples")
    parser.add_argument("--log", action="store_true", help="keep Blender's render log")
    args = parser.parse_args()
    global REPORT
    if not args.log:
        sys.stdout.flush()
        REPORT = os.fdopen(os.dup(1), "w")
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.close(devnull)
    config = QUICK if args.quick else FULL
    start = time.perf_counter()
    mode = "--quick" if args.quick else "full"
    say(f"# Lucent accuracy report (Blender {bpy.app.version_string}, {mode})")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        lighting_tables(folder, config)
        table(
            f"Other light settings, {config['size'][0]}x{config['size'][1]}: Lucent vs Cycles "
            f"({config['world_samples']} spp at pixel centres); relative error in %",
            ["case", "mean", "p95", "max"],
            other_light_rows(folder, config),
        )
        table(
            f"Known approximations, {config['size'][0]}x{config['size'][1]}: spot with a "
            f"radius vs Cycles ({config['world_samples']} spp at pixel centres); relative "
            "error in %",
            ["case", "mean", "p95", "max"],
            spot_radius_rows(folder, config),
        )
        table(
            "Area light on its axis: Lucent / Cycles irradiance, measured and from the exact "
            "integral (Lucent: a point with intensity P / pi along the axis)",
            ["case", "measured", "exact integral"],
            area_rows(folder, config),
        )
        table(
            f"Silhouettes vs EEVEE ({framing.EEVEE_SAMPLES} samples), alpha > 0.5, Lucent "
            "aa_samples 1; shifts in px. Coverage shift: alpha-weighted centroids, Lucent 8 AA",
            [
                "case",
                "size",
                "differing px",
                "outside 1 px band",
                "shapes",
                "max centroid shift",
                "max mean displacement",
                "coverage shift",
            ],
            framing_rows(folder, config),
        )
    say(f"\n({time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
