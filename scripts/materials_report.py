"""Principled materials against Cycles (max bounces 0): Lucent and EEVEE per sphere.

    .venv/bin/python scripts/materials_report.py [--samples 256] [--size 288x64] [--sets basic,...]

The scene is devkit/principled_scene.py (dielectrics at roughness 0.2 / 0.5 / 0.9, gold,
steel, an emissive sphere; a point light and a sun), the layered set (coat, tints, F82) and
the detail set (sheen, anisotropy). Prints a Markdown table of the mean
|dY| / mean Y over each sphere's interior pixels, in %.
"""

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=256, help="Cycles samples per pixel")
    parser.add_argument("--size", default="288x64")
    parser.add_argument("--sets", default=",".join(["basic", "layered", "detail"]))
    args = parser.parse_args(argv)
    size = tuple(int(v) for v in args.size.split("x"))
    load_lucent()
    from devkit import principled_scene as ps
    from devkit.builders import EEVEE

    for label in args.sets.split(","):
        spheres = ps.SETS[label]
        rows = {}
        with tempfile.TemporaryDirectory() as tmp:
            cycles = ps.render_cycles(tmp, samples=args.samples, size=size, spheres=spheres)
            index = ps.index_pass(cycles)
            for engine in ("LUCENT", EEVEE):
                out = ps.render_engine(engine, tmp, size=size, spheres=spheres)
                rows[engine] = ps.per_sphere_errors(
                    out["Combined"], cycles["Combined"], index, list(spheres)
                )
        names = list(spheres)
        print(f"\n{label}: {size[0]}x{size[1]}, Cycles {args.samples} spp; mean |dY| / mean Y, %\n")
        print("| engine | " + " | ".join(names) + " | mean | worst |")
        print("|---|" + "---|" * (len(names) + 2))
        for engine, errors in rows.items():
            values = [100 * errors[n] for n in names]
            cells = " | ".join(f"{v:.2f}" for v in values)
            print(f"| {engine} | {cells} | {np.mean(values):.2f} | {max(values):.2f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
