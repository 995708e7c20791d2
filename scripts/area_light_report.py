"""Area lights on the Principled spheres against Cycles (docs/WORLD.md "Area lights"): mean
|dY| / mean Y per sphere for Light Size Samples 1 / 4 / 16 and EEVEE, under a 3 m square, a
1 m disk and a 4 x 0.5 m strip 8.4 m away, and the warm 960 x 540 frame per count:

    .venv/bin/python scripts/area_light_report.py [--samples 256]
"""

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT)]

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402
from devkit.timing import warm_render_seconds  # noqa: E402

load_lucent()

from devkit import principled_scene as ps  # noqa: E402
from devkit.builders import EEVEE  # noqa: E402
from devkit.render_io import render_passes  # noqa: E402

LIGHTS = {
    "3 m square": {"shape": "SQUARE", "size": 3.0},
    "1 m disk": {"shape": "DISK", "size": 1.0},
    "4 x 0.5 m strip": {"shape": "RECTANGLE", "size": 4.0, "size_y": 0.5},
}
COUNTS = (1, 4, 16)
SIZE = (192, 44)


def summary(errors) -> str:
    worst = max(errors, key=errors.get)
    return f"{100 * np.mean(list(errors.values())):.2f} %, {worst} {100 * errors[worst]:.1f} %"


def frame_seconds(area, count, repeats=3) -> float:
    scene = ps.build_scene("LUCENT", size=(960, 540), area_light=area)
    scene.lucent.aa_samples = 8
    scene.lucent.light_size_samples = count
    return warm_render_seconds(repeats)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=256)
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp())
    names = list(ps.SPHERES)
    print("| light | " + " | ".join(f"Light Size Samples {c}" for c in COUNTS) + " | EEVEE |")
    print("|---|" + "---|" * (len(COUNTS) + 1))
    for label, area in LIGHTS.items():
        cycles = ps.render_cycles(folder, samples=args.samples, size=SIZE, area_light=area)
        index = ps.index_pass(cycles)
        cells = []
        for count in COUNTS:
            scene = ps.build_scene("LUCENT", size=SIZE, area_light=area)
            scene.lucent.aa_samples = 8
            scene.lucent.light_size_samples = count
            scene.render.filter_size = 0.0
            image = render_passes(scene, folder, "lucent")["Combined"]
            cells.append(summary(ps.per_sphere_errors(image, cycles["Combined"], index, names)))
        scene = ps.build_scene(EEVEE, size=SIZE, area_light=area)
        scene.render.filter_size = 0.0
        image = render_passes(scene, folder, "eevee")["Combined"]
        cells.append(summary(ps.per_sphere_errors(image, cycles["Combined"], index, names)))
        print(f"| {label} | " + " | ".join(cells) + " |")
    area = LIGHTS["3 m square"]
    print(
        "| frame, 3 m square | "
        + " | ".join(f"{frame_seconds(area, c):.3f} s" for c in COUNTS)
        + " | |"
    )


if __name__ == "__main__":
    main()
