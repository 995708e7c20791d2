"""Parallax occlusion mapping's time against its error (issue 10, point 5; docs/SURFACE_DETAIL.md
"Time against error"), in this process:

1. The search against the ground truth, float64 (no GPU): mean UV error in texels of the real-
   time search (reference/parallax.py pom_hit, the shader's twin) against the dense march and
   bisection (devkit/parallax_truth.py exact_hit), over the march's steps (Min/Max Steps), the
   secant refinement, the height image's size and the view's angle from the normal (a smooth
   height image, 10 cm of relief on a 1 m plane, 400 rays per angle), plain parallax beside.
2. The frame: devkit/relief_scene.py with its height baked into an image (256 texels unless
   the row says), against Cycles displacing the 256 x 256 grid for real (mean |dY| / mean Y,
   Lucent 8 AA at 192 x 128) and the warm 960 x 540 frame (8 AA, the best of 2 after one), for
   the same settings, texture sizes and a camera from 30 to 80 degrees off the normal.

    .venv/bin/python scripts/parallax_report.py [--plot PNG] [--cycles-samples 64] [--quick]

--quick: part 1 only.
"""

import argparse
import math
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

LUMA = np.array([0.2126, 0.7152, 0.0722])
# (Min Steps, Max Steps, Refinement): the default is (8, 32, 3).
SEARCHES = ((4, 8, 0), (4, 8, 3), (8, 16, 0), (8, 16, 3), (8, 32, 0), (8, 32, 3), (16, 64, 3))
ANGLES = (0, 30, 50, 70, 80)
TEXTURE_SIZES = (64, 256, 1024)
CAMERA_ANGLES = (30, 60, 80)
PLANE, MIDLEVEL, SCALE = 1.0, 0.5, 0.1


def _views(angle_deg, count):
    """The unit test's rays (the same seeds): base points, then views `angle_deg` off N."""
    rng = np.random.default_rng(int(angle_deg) + 1)
    uv0 = rng.uniform(0, 1, (count, 2))
    a = math.radians(angle_deg)
    phi = rng.uniform(0.0, 2.0 * np.pi, count)
    V = np.stack([np.sin(a) * np.cos(phi), np.sin(a) * np.sin(phi), np.full(count, np.cos(a))], 1)
    return uv0, V


def search_errors():
    """{(texels, search or 'parallax', angle): mean texel error against exact_hit}."""
    from devkit.parallax_truth import exact_hit, smooth_height
    from lucent.reference.parallax import pom_hit

    out = {}
    for texels in TEXTURE_SIZES:
        height = smooth_height(texels)
        for angle in ANGLES:
            uv0, V = _views(angle, 400)
            truth = exact_hit(height, uv0, V, MIDLEVEL, SCALE, PLANE)
            for search in SEARCHES:
                hit = pom_hit(height, uv0, V, MIDLEVEL, SCALE, PLANE, *search)
                out[texels, search, angle] = _texels(hit, truth, texels)
            out[texels, "parallax", angle] = _texels(_offset_limited(height, uv0, V), truth, texels)
    return out


def _offset_limited(height, uv0, V):
    """Plain parallax with offset limiting (thesis 7.1.4): the height at the base point along V."""
    from lucent.reference.parallax import bilinear

    h = (bilinear(height, uv0) - MIDLEVEL) * SCALE
    return uv0 + h[:, None] * V[:, :2] / PLANE


def _texels(a, b, texels):
    d = np.abs(a - b)
    d = np.minimum(d, 1.0 - d)  # the image repeats
    return float(np.linalg.norm(d, axis=1).mean() * texels)


def print_search_table(errors):
    print("\n### The search against the ground truth (mean texels)\n")
    print(
        "| height image | search (min-max steps + secant) | "
        + " | ".join(f"{a}°" for a in ANGLES)
        + " |"
    )
    print("|---|---|" + "---:|" * len(ANGLES))
    for texels in TEXTURE_SIZES:
        for search in (*SEARCHES, "parallax"):
            label = "parallax (offset limiting)" if search == "parallax" else _label(search)
            cells = " | ".join(f"{errors[texels, search, a]:.3f}" for a in ANGLES)
            print(f"| {texels}² | {label} | {cells} |")


def _label(search):
    lo, hi, refine = search
    return f"{lo}–{hi} + {refine}"


def frame_rows(cycles_samples, tmp):
    """[(what, search, texels, camera angle, error vs Cycles, frame seconds)]."""
    import bpy

    from devkit.comparison_scene import setup_cycles
    from devkit.relief_scene import build
    from devkit.render_io import render_passes
    from devkit.timing import warm_render_seconds

    configs = [("search", s, 256, 60) for s in SEARCHES]
    configs += [("texture", (8, 32, 3), t, 60) for t in TEXTURE_SIZES if t != 256]
    configs += [("view", (8, 32, 3), 256, a) for a in CAMERA_ANGLES if a != 60]
    configs += [("no self-shadows", (8, 32, 3), 256, 60)]
    configs += [("bump", None, 256, a) for a in CAMERA_ANGLES]
    references, rows = {}, []
    for what, search, texels, angle in configs:
        key = (texels, angle)
        if key not in references:
            scene = setup_cycles(_build(build, "CYCLES", texels, angle), cycles_samples)
            image = render_passes(scene, tmp, f"c{texels}_{angle}")["Combined"]
            references[key] = image[..., :3] @ LUMA
            bpy.ops.wm.read_homefile(use_empty=True)
        reference = references[key]
        shadows = "NONE" if what == "no self-shadows" else "SOFT"
        scene = _build(build, "LUCENT", texels, angle, search, shadows=shadows)
        scene.lucent.aa_samples = 8
        scene.render.filter_size = 0.0
        image = render_passes(scene, tmp, f"l{len(rows)}")["Combined"][..., :3] @ LUMA
        error = float(np.abs(image - reference).mean() / reference.mean())
        bpy.ops.wm.read_homefile(use_empty=True)
        scene = _build(build, "LUCENT", texels, angle, search, size=(960, 540), shadows=shadows)
        scene.lucent.aa_samples = 8
        seconds = warm_render_seconds(3)
        bpy.ops.wm.read_homefile(use_empty=True)
        rows.append((what, search, texels, angle, error, seconds))
        print(
            f"  {what} {search} {texels} {angle}°: {100 * error:.2f} %, {seconds:.3f} s", flush=True
        )
    return rows


def _build(build, engine, texels, angle, search=(8, 32, 3), size=None, shadows="SOFT"):
    """The relief scene with its height in a `texels` image, the camera `angle` off the normal
    at the same distance from the plane's centre; `search` None: Bump Only; `shadows`: the
    relief's Self-Shadows."""
    method = "BUMP" if search is None else "DISPLACEMENT"
    kw = {} if size is None else {"size": size}
    scene = build(engine, method, height_texels=texels, **kw)
    camera = scene.camera
    distance = math.hypot(1.9, 1.1)
    a = math.radians(angle)
    camera.location = (0.0, -distance * math.sin(a), distance * math.cos(a))
    camera.rotation_euler = (a, 0.0, 0.0)
    if search is not None:
        settings = scene.objects["Plane"].data.materials[0].lucent
        settings.parallax_min_steps, settings.parallax_max_steps, settings.parallax_refinement = (
            search
        )
        settings.parallax_self_shadows = shadows
    return scene


def print_frame_table(rows):
    print("\n### The frame against Cycles' displacement\n")
    print("| varied | search | height image | view | error vs Cycles | warm 960 × 540 frame |")
    print("|---|---|---:|---:|---:|---:|")
    for what, search, texels, angle, error, seconds in rows:
        label = "bump (Bump Only)" if search is None else _label(search)
        print(
            f"| {what} | {label} | {texels}² | {angle}° | {100 * error:.2f} % | {seconds:.3f} s |"
        )


def plot(path, errors, rows):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for search in (*SEARCHES, "parallax"):
        label = "parallax" if search == "parallax" else _label(search)
        left.plot(ANGLES, [errors[256, search, a] for a in ANGLES], marker="o", label=label)
    left.axhline(0.25, color="grey", linestyle=":", label="issue's 0.25 texel")
    left.set_yscale("symlog", linthresh=1e-3)  # exact hits (0) stay on the plot
    left.set_ylim(bottom=0.0)
    left.set_xlabel("view angle from the normal (°)")
    left.set_ylabel("mean UV error (texels of 256²)")
    left.set_title("search vs ground truth (float64)")
    left.legend(fontsize=7)
    kinds = (("search", "o"), ("texture", "s"), ("no self-shadows", "^"), ("bump", "x"))
    for what, marker in kinds:
        pts = [(r[5], 100 * r[4], r) for r in rows if r[0] == what and r[3] == 60]
        if pts:
            right.scatter([p[0] for p in pts], [p[1] for p in pts], marker=marker, label=what)
            for k, (x, y, r) in enumerate(pts):
                text = "bump" if r[1] is None else f"{_label(r[1])} {r[2]}²"
                offset = (3, 4 + 9 * (k % 3)) if what == "search" else (3, -10)
                right.annotate(text, (x, y), fontsize=6, xytext=offset, textcoords="offset points")
    right.set_xlabel("warm 960 × 540 frame (s, llvmpipe)")
    right.set_ylabel("error vs Cycles' displacement (%)")
    right.set_title("relief scene, 60° view")
    right.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"plot: {path}")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", default=None)
    parser.add_argument("--cycles-samples", type=int, default=64)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args(argv)
    load_lucent()
    errors = search_errors()
    print_search_table(errors)
    rows = []
    if not args.quick:
        with tempfile.TemporaryDirectory() as tmp:
            rows = frame_rows(args.cycles_samples, tmp)
        print_frame_table(rows)
    if args.plot:
        plot(args.plot, errors, rows)


if __name__ == "__main__":
    main(sys.argv[1:])
