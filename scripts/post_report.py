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

POST_PREFIXES = ("bloom", "exposure", "post_composite", "outline", "dof_", "motion_")
# The bright sphere crosses 152 px in the shutter at 960 x 540: Max Blur 80 px holds its half.
RECONSTRUCT = {"motion_blur_method": "RECONSTRUCT", "motion_max_blur": 80}
REAL_TIME = {"dof_method": "GATHER", **RECONSTRUCT}
EFFECTS = {"bloom": True, "auto_exposure": True, "color_grade": "SEPIA", "outline": True}
# label: (scene.lucent settings, depth of field, motion blur: True, "off" (the sphere moves,
# no blur) or False (a still scene))
CONFIGS = {
    "none": ({}, False, False),
    "bloom, dual filter (scatter)": ({"bloom": True}, False, False),
    "bloom, dual filter (add)": ({"bloom": True, "bloom_blend": "ADD"}, False, False),
    "bloom, thesis, separable": ({"bloom": True, "bloom_method": "THESIS"}, False, False),
    "bloom, thesis, 7 x 7": (
        {"bloom": True, "bloom_method": "THESIS", "bloom_kernel": "FULL_2D"},
        False,
        False,
    ),
    "auto exposure": ({"auto_exposure": True}, False, False),
    "sepia grade": ({"color_grade": "SEPIA"}, False, False),
    "outlines": ({"outline": True}, False, False),
    "depth of field, accumulated": ({}, True, False),
    "depth of field, gathered": ({"dof_method": "GATHER"}, True, False),
    "motion blur, accumulated (8 steps)": ({}, False, True),
    "motion blur, reconstructed": (RECONSTRUCT, False, True),
    "no motion blur (the moving scene)": ({}, False, "off"),
    "all, real-time modes": ({**EFFECTS, **REAL_TIME}, True, True),
    "all, DoF accumulated, motion reconstructed": ({**EFFECTS, **RECONSTRUCT}, True, True),
    "all, accumulated modes": (EFFECTS, True, True),
}
# The exact modes the real-time ones are measured against: 64 samples accumulated.
EXACT = {
    "depth of field, gathered": ({"aa_samples": 64}, True, False),
    "depth of field, accumulated": ({"aa_samples": 64}, True, False),
    "motion blur, reconstructed": ({"aa_samples": 64}, False, True),
    "motion blur, accumulated (8 steps)": ({"aa_samples": 64}, False, True),
    "no motion blur (the moving scene)": ({"aa_samples": 64}, False, True),
}
LUMA = np.array([0.2126, 0.7152, 0.0722])


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="960x540")
    parser.add_argument("--repeats", type=int, default=8, help="warm frames: the best counts")
    parser.add_argument("--plot", default=None, help="a PNG of the costs (docs/post_costs.png)")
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

    def scene_for(lucent, dof, motion):
        scene = build(size=(width, height), moving=bool(motion))
        scene.lucent.aa_samples = 8
        for key, value in lucent.items():
            setattr(scene.lucent, key, value)
        if dof:
            d = scene.camera.data.dof
            d.use_dof, d.focus_distance, d.aperture_fstop = True, 4.0, 0.5
        scene.render.use_motion_blur = motion is True
        return scene

    rows, images = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        scene = scene_for({}, False, False)
        scene.render.engine = "BLENDER_WORKBENCH"
        workbench_s = warm_render_seconds(args.repeats)
        exact = {}
        for label, config in EXACT.items():
            bpy.ops.wm.read_homefile(use_empty=True)
            scene = scene_for(*config)
            exact[label] = render_passes(scene, tmp, "exact")["Combined"][..., :3] @ LUMA
        for label, (lucent, dof, motion) in CONFIGS.items():
            bpy.ops.wm.read_homefile(use_empty=True)
            scene = scene_for(lucent, dof, motion)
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
        for label, reference in exact.items():
            luma = images[label][::-1][..., :3] @ LUMA
            error = np.abs(luma - reference).mean() / reference.mean()
            print(f"| {label} | {100 * error:.2f} % mean abs dY / Y (64 samples accumulated) |")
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

        if args.plot:
            _plot(args.plot, rows, width, height)


def _plot(path, rows, width, height):
    """The post passes' own time (each waited on) against the budget the issue's 1.5x leaves
    (half the frame without effects), each bar with the measured warm-frame ratio (which
    varies by about +-20 % between configurations here, more than most passes cost)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = [r[0] for r in rows][::-1]
    post_ms = [r[2] for r in rows][::-1]
    ratios = [r[1] / rows[0][1] for r in rows][::-1]
    budget = 0.5 * 1000.0 * rows[0][1]
    fig, ax = plt.subplots(figsize=(8.5, 0.34 * len(rows) + 1.4), dpi=100)
    ax.barh(labels, post_ms, color="#6a8fbf")
    ax.axvline(budget, color="#c44", linestyle="--", label="1.5x of the frame without effects")
    for k, (ms, ratio) in enumerate(zip(post_ms, ratios, strict=True)):
        ax.text(ms + 4, k, f"{ms:.0f} ms (frame {ratio:.2f}x)", va="center", fontsize=8)
    ax.set_xlabel(f"post passes, ms (each waited on; {width} x {height}, 8 samples, llvmpipe)")
    ax.set_xlim(0, max(max(post_ms), budget) * 1.45)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    print(f"plot: {path}")


if __name__ == "__main__":
    main(sys.argv[1:])
