"""Run time against error of the shading methods (thesis 6.4) and of the per-vertex half vector
(6.6.2), rendered with Lucent on spheres of several tessellations.

    python scripts/shading_methods.py [--size 512] [--runs 5] [--plot docs/shading_methods.png]

For each tessellation and method: the warm render time (median of --runs, 8 AA samples) and the
error against the per-pixel render of a 256x128-segment sphere (the reference), as the mean and
the 99th percentile of |method - reference| / the reference's peak over the sphere's pixels.
The material is plastic: Lambert diffuse plus a Blinn-Phong highlight (n = 60), lit by one point
light near the camera, so the highlight is what tessellation has to resolve.
"""

import argparse
import math
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

TESSELLATIONS = ((8, 4), (16, 8), (32, 16), (64, 32), (128, 64))
METHODS = ("FLAT", "GOURAUD", "HYBRID", "PER_PIXEL", "PER_PIXEL+VERTEX_H")


def _scene(size):
    from devkit.builders import add_camera, add_light, diffuse_material, empty_scene

    scene = empty_scene(size, size)
    mat = diffuse_material("Plastic", color=(0.6, 0.15, 0.05), principled=True)
    mat.lucent.specular_model = "BLINN_PHONG"
    mat.lucent.exponent = 60.0
    mat.lucent.specular_weight = 0.5
    add_light("POINT", energy=800.0, location=(1.5, -4.0, 2.0))
    add_camera(location=(0, -4.5, 0), rotation=(math.pi / 2, 0, 0), lens=50.0)
    return scene, mat


def _set_sphere(mat, segments, rings):
    from devkit.builders import add_sphere

    for obj in [o for o in bpy.data.objects if o.type == "MESH"]:
        bpy.data.objects.remove(obj)
    add_sphere(segments=segments, rings=rings, material=mat, smooth=True)


def _set_method(mat, method):
    mat.lucent.shading_method = method.split("+")[0]
    mat.lucent.per_vertex_half_vector = method.endswith("VERTEX_H")


def _render(scene, folder, runs):
    from devkit.render_io import render_passes

    times = []
    image = None
    for _ in range(runs + 1):  # the first render compiles the variant
        start = time.perf_counter()
        image = render_passes(scene, folder, "m")["Combined"]
        times.append(time.perf_counter() - start)
    return image, statistics.median(times[1:])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--plot", default=str(ROOT / "docs" / "shading_methods.png"))
    args = parser.parse_args(argv)
    load_lucent()
    scene, mat = _scene(args.size)
    folder = Path(tempfile.mkdtemp())
    _set_sphere(mat, 256, 128)
    _set_method(mat, "PER_PIXEL")
    reference, _ = _render(scene, folder, 1)
    mask = reference[..., 3] > 0.999
    peak = reference[..., :3][mask].max()
    rows = []
    for segments, rings in TESSELLATIONS:
        _set_sphere(mat, segments, rings)
        for method in METHODS:
            _set_method(mat, method)
            image, seconds = _render(scene, folder, args.runs)
            both = mask & (image[..., 3] > 0.999)
            error = np.abs(image[..., :3] - reference[..., :3])[both].max(axis=1) / peak
            rows.append(
                (
                    segments * rings * 2,
                    method,
                    seconds * 1000.0,
                    error.mean(),
                    np.percentile(error, 99),
                )
            )
    print(
        f"sphere, {args.size}x{args.size} px, 8 AA, median of {args.runs} warm renders; "
        "error vs a 65,536-triangle per-pixel reference, relative to its peak"
    )
    print("| triangles | method | ms | mean error | p99 error |")
    print("|---:|---|---:|---:|---:|")
    for tris, method, ms, mean, p99 in rows:
        print(f"| {tris} | {method} | {ms:.1f} | {mean:.4f} | {p99:.4f} |")
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4.5))
        for method in METHODS:
            pts = [(ms, p99) for tris, m, ms, _mean, p99 in rows if m == method]
            ax.plot(*zip(*pts, strict=True), marker="o", label=method.replace("_", " ").lower())
        ax.set_xlabel(f"render time, ms ({args.size}x{args.size}, 8 AA; 2 cores, llvmpipe)")
        ax.set_ylabel("p99 error / peak (vs 65k-triangle per-pixel)")
        ax.set_yscale("log")
        ax.set_title("Shading methods: time vs error on spheres of 64 ... 16k triangles")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()
