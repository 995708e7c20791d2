"""Shadows looked up once a pixel against at every AA sample (docs/SHADOWS.md "Once a pixel";
Render > Shadows > Evaluate): warm F12 frames of the demo scene with its three lights casting
PCSS shadows and of devkit/many_lights_scene.py with N shadowed point lights, Workbench in the
same process, each mode's error against the frame shaded at every one of --reference samples
(mean |difference| / the reference's mean, RGB; the worst 1 % of pixels).

    .venv/bin/python scripts/shadow_once_report.py [--size 960x540] [--samples 8]
        [--reference 64] [--shadowed 4,16] [--runs 2] [--error-size 480x270]
"""

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402, F401  (first: it makes bmesh and gpu importable)
import numpy as np  # noqa: E402

from devkit.builders import empty_scene  # noqa: E402
from devkit.load import load_lucent  # noqa: E402
from devkit.many_lights_scene import build  # noqa: E402
from devkit.render_io import render_passes  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402


def size_of(text):
    return tuple(int(v) for v in text.split("x"))


def demo(size, samples):
    from lucent.demo_scene import build_demo_scene

    scene = build_demo_scene()
    scene.render.resolution_x, scene.render.resolution_y = size
    for obj in scene.objects:
        if obj.type == "LIGHT":
            obj.data.use_shadow = True
    match_samples(scene, samples)
    return scene


def many(count):
    def make(size, samples):
        scene = empty_scene(*size)
        build(scene, count, count)
        match_samples(scene, samples)
        return scene

    return make


def errors(make, args, folder):
    """{mode: (mean, worst 1 %)} against every sample shaded at --reference samples."""
    scene = make(args.error_size, args.reference)
    scene.lucent.shadow_evaluation = "SAMPLE"
    reference = render_passes(scene, folder, "reference")["Combined"][..., :3]
    scene.lucent.aa_samples = args.samples
    out, images = {}, {}
    for mode in ("SAMPLE", "PIXEL"):
        scene.lucent.shadow_evaluation = mode
        images[mode] = render_passes(scene, folder, mode)["Combined"][..., :3]
        out[mode] = _error(images[mode], reference)
    out["lost"] = _error(images["PIXEL"], images["SAMPLE"])  # what once a pixel changes
    return out


def _error(image, reference):
    """(mean, worst 1 %) of |image - reference| over the reference's mean."""
    relative = np.abs(image - reference).mean(axis=-1) / reference.mean()
    return float(relative.mean()), float(np.percentile(relative, 99))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=size_of, default=(960, 540))
    parser.add_argument("--error-size", type=size_of, default=(480, 270))
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--reference", type=int, default=64)
    parser.add_argument("--shadowed", default="4,16")
    parser.add_argument("--runs", type=int, default=2)
    args = parser.parse_args(argv)
    load_lucent()
    folder = Path(tempfile.mkdtemp(prefix="lucent_once_"))
    cases = [("demo, 3 PCSS lights", demo)]
    cases += [(f"{n} shadowed point lights", many(n)) for n in map(int, args.shadowed.split(","))]
    print(
        "| scene | every sample | once a pixel | Workbench | once / every | error every "
        "(mean, worst 1 %) | error once | once against every |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for label, make in cases:
        scene = make(args.size, args.samples)
        seconds = {}
        for mode in ("SAMPLE", "PIXEL"):
            scene.lucent.shadow_evaluation = mode
            seconds[mode] = warm_engine_seconds(scene, "LUCENT", args.runs)
        workbench = warm_engine_seconds(scene, "BLENDER_WORKBENCH", args.runs)
        found = errors(make, args, folder)
        every, once, lost = found["SAMPLE"], found["PIXEL"], found["lost"]
        print(
            f"| {label} | {seconds['SAMPLE']:.3f} s | {seconds['PIXEL']:.3f} s "
            f"({seconds['PIXEL'] / workbench:.2f}× Workbench) | {workbench:.3f} s | "
            f"{seconds['PIXEL'] / seconds['SAMPLE']:.2f} | {100 * every[0]:.3f} %, "
            f"{100 * every[1]:.2f} % | {100 * once[0]:.3f} %, {100 * once[1]:.2f} % | "
            f"{100 * lost[0]:.3f} %, {100 * lost[1]:.2f} % |",
            flush=True,
        )


if __name__ == "__main__":
    main()
