"""The world light's occlusion against Cycles (docs/WORLD.md "Occlusion"): the issue's
grey-world scene (devkit/comparison_scene.py: a Lambert sphere and cube on a plane, a point
light, a world of 0.3) without Ambient Occlusion and with each method, EEVEE beside them, the
visibility per object, and the 960 x 540 frame, warm and with the sphere moved before each
frame (the sky maps drawn again):

    .venv/bin/python scripts/occlusion_report.py [--samples 512]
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

from devkit.builders import EEVEE  # noqa: E402
from devkit.comparison_scene import (  # noqa: E402
    LIGHT_CASES,
    build_scene,
    comparison_mask,
    normal_pass,
    relative_error_stats,
    render_cycles,
    render_lucent,
)
from devkit.render_io import render_passes  # noqa: E402

SIZE = (192, 128)
GREY = ((0.3, 0.3, 0.3), 1.0)


METHODS = {"no occlusion": None, "Screen Space (GTAO)": "SCREEN", "Sky Maps": "SKY_MAPS"}


def _settings(method) -> dict:
    if method is None:
        return {"world_occlusion": False}
    return {"world_occlusion": True, "world_occlusion_method": method}


def lucent(folder, method, size=SIZE, **kw):
    return render_lucent(folder, 8, 0.0, _settings(method), size=size, **kw)["Combined"]


def frame_seconds(method, repeats=3) -> tuple:
    """(warm seconds, seconds with the sphere moved before each frame)."""
    import time

    import bpy

    scene = build_scene(
        "LUCENT", light=LIGHT_CASES["point"][0], world=GREY, shadows=True, size=(960, 540)
    )
    scene.lucent.aa_samples = 8
    for name, value in _settings(method).items():
        setattr(scene.lucent, name, value)
    warm = warm_render_seconds(repeats)
    sphere = next(o for o in scene.objects if o.pass_index == 2)
    moving = []
    for _ in range(repeats):
        sphere.location.x += 0.01
        start = time.perf_counter()
        bpy.ops.render.render(write_still=False)
        moving.append(time.perf_counter() - start)
    return warm, min(moving)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=512)
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp())
    kw = dict(light=LIGHT_CASES["point"][0], world=GREY, shadows=True)
    cycles = render_cycles(folder, args.samples, size=SIZE, **kw)
    mask = comparison_mask(cycles["Combined"], cycles["Depth"], normal_pass(cycles))
    print("| | mean | p95 | warm 960 x 540 frame | an object moving |\n|---|---:|---:|---:|---:|")
    for label, method in METHODS.items():
        stats = relative_error_stats(lucent(folder, method, **kw), cycles["Combined"], mask)
        warm, moving = frame_seconds(method)
        print(
            f"| Lucent, {label} | {100 * stats['mean']:.1f} % | {100 * stats['p95']:.1f} % "
            f"| {warm:.2f} s | {moving:.2f} s |"
        )
    scene = build_scene(EEVEE, size=SIZE, **kw)
    scene.render.filter_size = 0.0
    scene.eevee.taa_render_samples = 64
    stats = relative_error_stats(
        render_passes(scene, folder, "eevee")["Combined"], cycles["Combined"], mask
    )
    print(f"| EEVEE | {100 * stats['mean']:.1f} % | {100 * stats['p95']:.1f} % | | |")
    # The visibility alone: the grey world without the lamp, over Lucent's unoccluded render.
    world_only = dict(light=None, world=GREY, shadows=True)
    truth = render_cycles(folder, args.samples, size=SIZE, **world_only)
    index = truth["Object Index"]
    index = np.rint(index[..., 0] if index.ndim == 3 else index)
    y = {m: lucent(folder, m, **world_only)[..., :3].sum(-1) for m in METHODS.values()}
    true_vis = truth["Combined"][..., :3].sum(-1) / y[None]
    mask = comparison_mask(truth["Combined"], truth["Depth"], normal_pass(truth))
    for name, i in (("ground", 0), ("cube", 1), ("sphere", 2)):
        m = mask & (index == i)
        cells = ", ".join(
            f"{label} {(y[method] / y[None])[m].mean():.3f}"
            for label, method in METHODS.items()
            if method
        )
        print(f"visibility {name}: Cycles {true_vis[m].mean():.3f}, {cells}")


if __name__ == "__main__":
    main()
