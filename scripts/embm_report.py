"""EMBM against the exact reflection (docs/SURFACE_DETAIL.md "EMBM"): the bumped mirror sphere
of devkit/embm_scene.py under the forest HDRI, Cycles (Glossy, roughness 0) against Lucent's
per-pixel form and EMBM's dU/dV form at several scales:

    .venv/bin/python scripts/embm_report.py
"""

import math
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT)]

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

load_lucent()

from devkit.comparison_scene import setup_cycles  # noqa: E402
from devkit.embm_scene import embm_scene  # noqa: E402
from devkit.principled_scene import index_pass, luminance, sphere_masks  # noqa: E402
from devkit.render_io import render_passes  # noqa: E402

FORMS = (
    ("Per-Pixel Normal", "REFLECT", 0.0),
    ("EMBM, scale 1/pi", "EMBM", 1.0 / math.pi),
    ("EMBM, scale 0.1", "EMBM", 0.1),
    ("EMBM, scale 0.05", "EMBM", 0.05),
    ("EMBM, scale 0", "EMBM", 0.0),
    ("no reflection", "NONE", 0.0),
)


def main():
    folder = Path(tempfile.mkdtemp())
    cycles = render_passes(setup_cycles(embm_scene("CYCLES"), 64), folder, "cycles")
    inside = sphere_masks(index_pass(cycles), 1, erode=2)[0]
    reference = luminance(cycles["Combined"])[inside]
    print("| form | error |\n|---|---:|")
    for label, environment, scale in FORMS:
        scene = embm_scene("LUCENT", environment, scale=scale)
        scene.lucent.aa_samples = 1
        y = luminance(render_passes(scene, folder, "lucent")["Combined"])[inside]
        print(f"| {label} | {100 * np.abs(y - reference).mean() / reference.mean():.2f} % |")


if __name__ == "__main__":
    main()
