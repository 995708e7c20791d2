"""The world's light: time against error of the glossy lobes over an HDRI world (World Lobe
Samples, 0 = the split sum), per bundled HDRI, against Cycles; the diffuse irradiance's
spherical-harmonic orders against the exact convolution; the bake's cost.

    .venv/bin/python scripts/world_report.py [--hdris forest,city,...] [--samples 0,4,16,64]
        [--suns 1] [--cycles-samples 1024] [--aa 16] [--eevee] [--time-size 960x540] [--runs 5]

Error: devkit/world_scene.py's Principled spheres (Lambert, rough, glossy, gold, steel,
coated; each invisible to the others' rays) under the HDRI alone, against Cycles (max bounces
0), mean |dY| / mean Y per sphere; Lucent's --aa samples at the pixel centre, each taking its
own directions over the lobes. Time: the six spheres at --time-size with 8 AA samples, warm,
median of --runs renders, against the same frame under a constant world, in this process; the
bake: a first frame of a new world less a warm one.
"""

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402


def _errors(hdri, counts, suns, cycles_samples, aa, eevee, tmp):
    import bpy

    from devkit.builders import EEVEE
    from devkit.comparison_scene import setup_cycles
    from devkit.principled_scene import per_sphere_errors
    from devkit.render_io import render_passes
    from devkit.world_scene import SPHERES, hdri_spheres_scene

    names = tuple(SPHERES)
    build = hdri_spheres_scene(hdri, names)
    cycles = render_passes(setup_cycles(build("CYCLES"), cycles_samples), tmp, "cycles")
    index = cycles["Object Index"]
    rows = {}
    for count in counts:
        for sun_count in suns:
            scene = build("LUCENT")
            scene.lucent.aa_samples = aa
            scene.lucent.world_lobe_samples = count
            scene.world.sun_threshold = 10.0 if sun_count else 0.0
            scene.lucent.world_suns = max(sun_count, 1)
            scene.render.filter_size = 0.0
            out = render_passes(scene, tmp, f"lucent_{count}_{sun_count}")
            label = f"Lucent {count}" + (f", {sun_count} suns" if len(suns) > 1 else "")
            rows[label] = per_sphere_errors(out["Combined"], cycles["Combined"], index, names)
    if eevee:
        scene = build(EEVEE)
        scene.eevee.taa_render_samples = 64
        out = render_passes(scene, tmp, "eevee")
        rows["EEVEE"] = per_sphere_errors(out["Combined"], cycles["Combined"], index, names)
    bpy.ops.wm.read_homefile(use_empty=True)
    return names, rows


def _timing(size, runs, counts, tmp):
    """(bake seconds, {World Lobe Samples: warm seconds}, warm seconds under a constant world)."""
    import bpy

    import lucent.final_render as fr
    from devkit.builders import set_world_color
    from devkit.world_scene import hdri_spheres_scene

    def frame():
        start = time.perf_counter()
        bpy.ops.render.render()
        return time.perf_counter() - start

    scene = hdri_spheres_scene("forest")("LUCENT")
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.lucent.aa_samples = 8
    scene.render.filepath = str(Path(tmp) / "timing")
    warm = {}
    for count in counts:
        scene.lucent.world_lobe_samples = count
        frame()  # compile
        warm[count] = statistics.median(frame() for _ in range(runs))
    world = fr.final_renderer().pass_for("world_light")
    bakes = []
    for _ in range(runs):
        world.free()  # the bake and maps made again, the shaders kept
        fr.final_renderer().world_bake.free()
        bakes.append(frame())
    bake = statistics.median(bakes) - warm[counts[-1]]
    tree = scene.world.node_tree
    for node in [n for n in tree.nodes if n.type not in ("OUTPUT_WORLD", "BACKGROUND")]:
        tree.nodes.remove(node)
    set_world_color(scene, (0.5, 0.5, 0.5))
    frame()
    constant = statistics.median(frame() for _ in range(runs))
    return bake, warm, constant


def _bake_2k(runs, tmp):
    """{World Lobe Samples: seconds} to bake a 2K HDRI (the forest one, each texel doubled to
    2048 x 1024): a first frame of the new world less a warm one, one gold sphere, 1 AA."""
    import bpy

    import lucent.final_render as fr
    from devkit.world_scene import hdri_spheres_scene

    scene = hdri_spheres_scene("forest", ("gold",))("LUCENT")
    env = next(n for n in scene.world.node_tree.nodes if n.type == "TEX_ENVIRONMENT")
    w, h = env.image.size
    pixels = np.empty(w * h * 4, np.float32)
    env.image.pixels.foreach_get(pixels)
    doubled = np.repeat(np.repeat(pixels.reshape(h, w, 4), 2, axis=0), 2, axis=1)
    image = bpy.data.images.new("forest 2K", 2 * w, 2 * h, float_buffer=True)
    image.pixels.foreach_set(doubled.ravel())
    env.image = image
    scene.lucent.aa_samples = 1
    scene.render.filepath = str(Path(tmp) / "bake")
    world = fr.final_renderer().pass_for("world_light")
    out = {}
    for samples in (16, 0):
        scene.lucent.world_lobe_samples = samples
        bpy.ops.render.render()
        first = []
        for _ in range(runs):
            world.free()
            fr.final_renderer().world_bake.free()
            start = time.perf_counter()
            bpy.ops.render.render()
            first.append(time.perf_counter() - start)
        start = time.perf_counter()
        bpy.ops.render.render()
        out[samples] = statistics.median(first) - (time.perf_counter() - start)
    return out


def _sh_table(hdris):
    import bpy

    from devkit.world_scene import hdri_path
    from lucent.reference import world_light as wl

    lines = ["| HDRI | order 1 | order 2 | order 3 | order 4 |", "|---|---|---|---|---|"]
    for hdri in hdris:
        image = bpy.data.images.load(hdri_path(hdri), check_existing=True)
        w, h = image.size
        pixels = np.empty(w * h * 4, np.float32)
        image.pixels.foreach_get(pixels)
        radiance = wl.box_downsample(pixels.reshape(h, w, 4).astype(np.float64), 128, 64)
        exact = wl.irradiance_map(radiance, 64, 32)
        normals = wl.texel_directions(64, 32).reshape(-1, 3)
        cells = []
        for order in (1, 2, 3, 4):
            sh = wl.sh_irradiance(radiance, normals, order).reshape(exact.shape)
            cells.append(f"{100 * np.abs(sh - exact).mean() / exact.mean():.2f} %")
        lines.append(f"| {hdri} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--hdris", default="city,courtyard,forest,interior,night,studio,sunrise,sunset"
    )
    parser.add_argument("--samples", default="0,16,64")
    parser.add_argument(
        "--suns",
        default="1",
        help="World > Sun > Lights values at the default threshold 10 (0: threshold 0, no sun)",
    )
    parser.add_argument("--cycles-samples", type=int, default=1024)
    parser.add_argument("--aa", type=int, default=16)
    parser.add_argument("--eevee", action="store_true")
    parser.add_argument("--time-size", default="960x540")
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args(argv)
    load_lucent()
    counts = [int(c) for c in args.samples.split(",")]
    hdris = args.hdris.split(",")
    suns = [int(t) for t in args.suns.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        for hdri in hdris:
            names, rows = _errors(hdri, counts, suns, args.cycles_samples, args.aa, args.eevee, tmp)
            print(f"\n{hdri} (Cycles {args.cycles_samples} spp, Lucent {args.aa} AA)")
            print("| | " + " | ".join(names) + " | mean |")
            print("|---" * (len(names) + 2) + "|")
            for label, errors in rows.items():
                values = [100 * errors[n] for n in names]
                cells = " | ".join(f"{v:.2f} %" for v in values)
                print(f"| {label} | {cells} | {np.mean(values):.2f} % |")
        print(
            "\nDiffuse irradiance, spherical harmonics against the exact convolution (mean |d| / mean):"
        )
        print(_sh_table(hdris))
        size = tuple(int(v) for v in args.time_size.split("x"))
        bake, warm, constant = _timing(size, args.runs, counts, tmp)
        print(f"\nwarm frames, {size[0]}x{size[1]}, 8 AA, median of {args.runs}:")
        print(f"constant world {constant:.3f} s")
        for count, seconds in warm.items():
            print(f"HDRI, World Lobe Samples {count}: {seconds:.3f} s ({seconds / constant:.2f}x)")
        print(f"the bake (World Lobe Samples {counts[-1]}): {bake:.3f} s")
        for samples, seconds in _bake_2k(args.runs, tmp).items():
            print(f"a 2K HDRI's bake, World Lobe Samples {samples}: {seconds:.3f} s")


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else sys.argv[1:])
