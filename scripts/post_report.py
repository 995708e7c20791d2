"""The post effects' cost and error at 960 x 540 (docs/POST.md "Costs"): devkit/post_scene.py
at 8 render samples, each effect alone and all together, warm F12 frames in this process
(Workbench's frame of the same scene for scale); the post passes' own milliseconds from the
stats (each pass waited on); each effect's error against its exact mode: the bloom against its
float64 twin of the frame without it, the meter's exposure against every pixel's (NumPy).

    .venv/bin/python scripts/post_report.py [--size 960x540] [--repeats 3]
"""

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

POST_PREFIXES = ("bloom", "exposure", "post_composite")
# label: (scene.lucent settings, scene.render settings)
CONFIGS = {
    "none": ({}, {}),
    "bloom, dual filter (scatter)": ({"bloom": True}, {}),
    "bloom, dual filter (add)": ({"bloom": True, "bloom_blend": "ADD"}, {}),
    "bloom, thesis, separable": ({"bloom": True, "bloom_method": "THESIS"}, {}),
    "bloom, thesis, 7 x 7": (
        {"bloom": True, "bloom_method": "THESIS", "bloom_kernel": "FULL_2D"},
        {},
    ),
    "auto exposure": ({"auto_exposure": True}, {}),
    "sepia grade": ({"color_grade": "SEPIA"}, {}),
    "depth of field": ({}, {"dof": True}),
    "bloom + exposure + grade + depth of field": (
        {"bloom": True, "auto_exposure": True, "color_grade": "SEPIA"},
        {"dof": True},
    ),
    "motion blur (8 steps)": ({}, {"motion": True}),
    "all of them with motion blur": (
        {"bloom": True, "auto_exposure": True, "color_grade": "SEPIA"},
        {"dof": True, "motion": True},
    ),
}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="960x540")
    parser.add_argument("--repeats", type=int, default=6, help="warm frames: the best counts")
    args = parser.parse_args(argv)
    width, height = (int(v) for v in args.size.split("x"))
    load_lucent()
    import bpy

    from devkit.post_scene import build
    from devkit.render_io import render_passes
    from devkit.timing import warm_render_seconds
    from lucent.core.post.post_options import read_bloom, read_exposure
    from lucent.reference import bloom as twin
    from lucent.reference import exposure as exposure_twin

    def scene_for(lucent, other):
        scene = build(size=(width, height), moving=other.get("motion", False))
        scene.lucent.aa_samples = 8
        for key, value in lucent.items():
            setattr(scene.lucent, key, value)
        if other.get("dof"):
            dof = scene.camera.data.dof
            dof.use_dof, dof.focus_distance, dof.aperture_fstop = True, 4.0, 2.8
        scene.render.use_motion_blur = other.get("motion", False)
        return scene

    rows, images = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        scene = scene_for({}, {})
        scene.render.engine = "BLENDER_WORKBENCH"
        workbench_s = warm_render_seconds(args.repeats)
        for label, (lucent, other) in CONFIGS.items():
            bpy.ops.wm.read_homefile(use_empty=True)
            scene = scene_for(lucent, other)
            images[label] = render_passes(scene, tmp, f"r{len(rows)}")["Combined"][::-1]
            seconds = warm_render_seconds(args.repeats)
            # A warm frame again, each pass waited on: the post passes' own time.
            stats_file = Path(tmp) / f"stats{len(rows)}.jsonl"
            os.environ["LUCENT_STATS"] = str(stats_file)
            bpy.ops.render.render(write_still=False)
            del os.environ["LUCENT_STATS"]
            passes = json.loads(stats_file.read_text().splitlines()[-1])["passes"]
            post_ms = sum(p["ms"] for p in passes if p["name"].startswith(POST_PREFIXES))
            options = (read_bloom(scene.lucent), read_exposure(scene.lucent))
            rows.append((label, seconds, post_ms, options))
        plain = images["none"].astype(np.float64)
        print(f"\n{width} x {height}, 8 render samples; Workbench {workbench_s:.3f} s\n")
        print("| effect | warm frame | × no effect | × Workbench | post passes (sync) |")
        print("|---|---:|---:|---:|---:|")
        base = rows[0][1]
        for label, seconds, post_ms, _scene in rows:
            print(
                f"| {label} | {seconds:.3f} s | {seconds / base:.2f} | "
                f"{seconds / workbench_s:.2f} | {post_ms:.1f} ms |"
            )
        print("\n| effect | error against its exact mode |\n|---|---|")
        for label, _s, _ms, (bloom, _exposure) in rows[1:5]:
            if bloom.method == "THESIS":
                blurred = twin.thesis_blur(plain)
                reference = twin.composite_thesis(
                    plain, blurred, bloom.threshold, bloom.strength, bloom.tint
                )
            else:
                levels = twin.chain_length(width, height, bloom.size)
                canvas, offset = twin.dual_canvas(width, height, levels)
                highlight = twin.on_canvas(
                    twin.highlights(plain, bloom.threshold, bloom.knee, bloom.maximum),
                    canvas,
                    offset,
                )
                chain = twin.dual_bloom(highlight, levels, karis=not bloom.scatter)
                reference = twin.composite_dual(
                    plain, chain, highlight, bloom.strength, bloom.tint, bloom.scatter, offset
                )
            error = np.abs(images[label] - reference).max() / np.abs(reference).max()
            print(f"| {label} | {error:.1e} of the peak (float64 twin) |")
        options = rows[5][3][1]
        sums, counts = exposure_twin.block_log_luminance(plain)
        for low, high in ((options.low_percent, options.high_percent), (0.0, 100.0)):
            o = type(options)(low, high, options.compensation, options.min_ev, options.max_ev)
            blocks = exposure_twin.metered_ev(sums, counts, o)
            pixels = exposure_twin.pixel_ev(plain, o)
            print(
                f"| auto exposure {low:.0f}-{high:.0f} % | {abs(blocks - pixels):.4f} EV "
                f"(meter {blocks:.4f}, every pixel {pixels:.4f}) |"
            )


if __name__ == "__main__":
    main(sys.argv[1:])
