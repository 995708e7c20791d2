"""A relief against Cycles' real displacement (docs/SURFACE_DETAIL.md "Parallax occlusion
mapping"): devkit/relief_scene.py's plane drawn by parallax occlusion mapping (Displacement
Only) and as a bump (Bump Only), mean |dY| / mean Y against Cycles displacing its 256 x 256
grid, and the warm 960 x 540 frame of each (8 AA), in this process.

    .venv/bin/python scripts/relief_report.py [--cycles-samples 64] [--gallery PNG]

--gallery: the thesis's figure on this scene (Cycles' real displacement; Lucent's Surface
Mapping None, Emboss, Bump, Parallax, Parallax Occlusion) side by side, 384 x 256 each.
"""

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

LUMA = np.array([0.2126, 0.7152, 0.0722])
METHODS = {"parallax occlusion (Displacement Only)": "DISPLACEMENT", "bump (Bump Only)": "BUMP"}


GALLERY = (
    ("None", "NONE"),
    ("Emboss", "EMBOSS"),
    ("Bump", "BUMP"),
    ("Parallax", "PARALLAX"),
    ("POM", "POM"),
)


def _gallery(path, cycles_samples, tmp):
    from devkit.comparison_scene import setup_cycles
    from devkit.display import save_panels
    from devkit.relief_scene import build
    from devkit.render_io import render_passes

    size = (384, 256)
    cycles = setup_cycles(build("CYCLES", size=size), cycles_samples)
    panels = [("Cycles (displaced)", render_passes(cycles, tmp, "g_cycles")["Combined"])]
    for label, mode in GALLERY:
        scene = build("LUCENT", size=size)
        scene.lucent.aa_samples = 16
        scene.objects["Plane"].data.materials[0].lucent.surface_mapping = mode
        panels.append((f"Lucent {label}", render_passes(scene, tmp, f"g_{mode}")["Combined"]))
    save_panels(path, panels, size)
    print(f"gallery: {path}")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles-samples", type=int, default=64)
    parser.add_argument("--gallery", default=None)
    args = parser.parse_args(argv)
    load_lucent()
    if args.gallery:
        with tempfile.TemporaryDirectory() as tmp:
            _gallery(args.gallery, args.cycles_samples, tmp)
        return
    import bpy

    from devkit.comparison_scene import setup_cycles
    from devkit.relief_scene import build
    from devkit.render_io import render_passes
    from devkit.timing import warm_render_seconds

    with tempfile.TemporaryDirectory() as tmp:
        cycles = render_passes(setup_cycles(build("CYCLES"), args.cycles_samples), tmp, "c")
        reference = cycles["Combined"][..., :3] @ LUMA
        print("| Lucent | error vs Cycles | warm 960 x 540 frame |\n|---|---:|---:|")
        for label, method in METHODS.items():
            scene = build("LUCENT", method)
            scene.lucent.aa_samples = 8
            scene.render.filter_size = 0.0
            image = render_passes(scene, tmp, method)["Combined"][..., :3] @ LUMA
            error = np.abs(image - reference).mean() / reference.mean()
            bpy.ops.wm.read_homefile(use_empty=True)
            scene = build("LUCENT", method, size=(960, 540))
            scene.lucent.aa_samples = 8
            seconds = warm_render_seconds(3)
            bpy.ops.wm.read_homefile(use_empty=True)
            print(f"| {label} | {100 * error:.1f} % | {seconds:.3f} s |")


if __name__ == "__main__":
    main(sys.argv[1:])
