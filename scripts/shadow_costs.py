"""Shadow maps: run time against error. Prints Markdown tables, saves docs/shadow_costs.png.

1. Map size (512 ... 4096) x filter (NONE, PCF r=1, PCF r=2, POISSON r=1, PCSS with a sun
   of angle 0) x bias preset (defaults 1.0/1.0/1.5, half, double, no normal offset).
   Scene: four convex casters (three rotated cubes at several heights and a tall thin box
   standing on the ground, for contact) over a ground plane under a sun 40 degrees from the
   zenith, seen by an orthographic top camera (WIDTH x WIDTH px, 1 AA sample, so each pixel
   is one sample at its centre). The exact hard shadow is the union of the casters' convex
   hulls projected along the sun onto z = 0 (devkit/polygons.py).
   Ground pixels are those outside every caster's top-view footprint (and >= 1 px from it);
   a ground pixel is "rendered shadowed" when its red channel is below half the lit value.
   Reported: misclassified ground pixels farther than 1.5 px from the exact outline ("far"),
   all misclassified ground pixels ("all"), and acne: pixels darker than 99.9 % of the lit
   value on a lone plane under a sun at 89 degrees from the zenith (same camera), where
   nothing can shadow anything; and sphere acne: on a lone smooth sphere under a sun 60 deg
   from the zenith, pixels with N.L > 0.2 (so surely lit) darker than 90 % of the exact
   N.L shading (a curved receiver is what the normal offset is for).
   Times (LUCENT_STATS, GPU-synchronised passes): shadow = sum of shadow[*] passes,
   surface = surface[0], frame = total_ms of the final render. Each time is the best and the
   median of the 2 renders per bias preset (the bias does not change the work), after one
   warm-up render per map size and filter (shader compilation, atlas allocation).
2. Lights 1, 2, 4, 8, 16 with shadows (spots and points alternating on a ring above the
   scene), default map size and filter: frame ms, shadow ms, shadow layers planned and
   shadow passes run (a point light has up to 6 layers; faces seeing nothing are skipped).

    .venv/bin/python scripts/shadow_costs.py [--quick] [--size 512] [--png docs/shadow_costs.png]
                                             [--json out.json]
"""

import argparse
import json
import math
import os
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

SUN = 3.0
ALBEDO = 0.8
LIT = ALBEDO * SUN / math.pi
EXTENT = 8.0  # world units across the top camera's view
SUN_ZENITH = 40.0
SUN_AZIMUTH = 20.0
ACNE_ZENITHS = (45.0, 70.0, 85.0, 89.0)
SPHERE_RADIUS = 3.0
SPHERE_ZENITH = 60.0

FILTERS = {  # label -> (shadow_filter, kernel radius)
    "NONE": ("NONE", 1),
    "PCF r=1": ("PCF", 1),
    "PCF r=2": ("PCF", 2),
    "POISSON r=1": ("POISSON", 1),
    "PCSS (angle 0)": ("PCSS", 1),
}
BIAS = {  # label -> (constant, slope, normal offset), texels at the receiver
    "default 1/1/1.5": (1.0, 1.0, 1.5),
    "half 0.5/0.5/0.75": (0.5, 0.5, 0.75),
    "double 2/2/3": (2.0, 2.0, 3.0),
    "no normal offset 1/1/0": (1.0, 1.0, 0.0),
    "normal offset only 0/0/1.5": (0.0, 0.0, 1.5),
    "zero 0/0/0": (0.0, 0.0, 0.0),
}
CASTERS = (  # (size, location, rotation, scale)
    (1.0, (-1.6, 1.2, 1.0), (0.3, 0.2, 0.5), (1, 1, 1)),
    (0.8, (1.3, 1.4, 2.2), (0.6, 0.1, 0.9), (1, 1, 1)),
    (0.6, (0.6, -1.7, 0.55), (0.2, 0.7, 0.1), (1, 1, 1)),
    (1.0, (-1.2, -1.4, 1.0), (0.0, 0.0, 0.4), (0.3, 0.3, 2.0)),  # tall box on the ground
)


def _sun_rotation(zenith_deg, azimuth_deg=SUN_AZIMUTH):
    return (math.radians(zenith_deg), 0.0, math.radians(azimuth_deg))


def build_scene(size, acne=None):
    """The caster scene, or with `acne` (a zenith angle in degrees) a lone plane."""
    from devkit.builders import (
        add_camera,
        add_cube,
        add_light,
        add_plane,
        diffuse_material,
        empty_scene,
    )

    scene = empty_scene(size, size)
    scene.lucent.aa_samples = 1
    scene.render.film_transparent = True
    add_plane(size=12.0, material=diffuse_material(color=(ALBEDO,) * 3))
    casters = []
    if acne is None:
        for k, (s, loc, rot, scl) in enumerate(CASTERS):
            casters.append(
                add_cube(
                    size=s,
                    material=diffuse_material(f"C{k}"),
                    location=loc,
                    rotation=rot,
                    scale=scl,
                    name=f"Caster{k}",
                )
            )
    sun = add_light("SUN", energy=SUN, rotation=_sun_rotation(acne or SUN_ZENITH), angle=0.0)
    add_camera(location=(0, 0, 20), ortho_scale=EXTENT, clip_end=100.0)
    bpy.context.view_layer.update()
    return scene, sun, casters


def build_sphere(size):
    """A lone smooth sphere (radius SPHERE_RADIUS, 96 x 48 segments) under a sun SPHERE_ZENITH
    deg from the zenith; returns (scene, lit mask to test, expected value per pixel)."""
    from devkit.builders import add_camera, add_light, add_sphere, diffuse_material, empty_scene

    scene = empty_scene(size, size)
    scene.lucent.aa_samples = 1
    scene.render.film_transparent = True
    add_sphere(
        radius=SPHERE_RADIUS,
        segments=96,
        rings=48,
        material=diffuse_material(color=(ALBEDO,) * 3),
        smooth=True,
    )
    sun = add_light("SUN", energy=SUN, rotation=_sun_rotation(SPHERE_ZENITH), angle=0.0)
    add_camera(location=(0, 0, 20), ortho_scale=EXTENT, clip_end=100.0)
    bpy.context.view_layer.update()
    to_light = -(np.array(sun.matrix_world)[:3, :3] @ np.array([0.0, 0.0, -1.0]))
    centres = (np.arange(size) + 0.5) / size * EXTENT - EXTENT / 2
    x, y = np.meshgrid(centres, -centres)
    r2 = x * x + y * y
    normal = np.stack([x, y, np.sqrt(np.maximum(SPHERE_RADIUS**2 - r2, 0.0))], -1)
    n_dot_l = normal @ to_light / SPHERE_RADIUS
    # Well inside the silhouette and away from the terminator: must be fully lit.
    mask = (r2 < (0.98 * SPHERE_RADIUS) ** 2) & (n_dot_l > 0.2)
    return scene, mask, LIT * np.maximum(n_dot_l, 0.0)


def exact_masks(sun, casters, size):
    """(shadow, edge distance in px, ground mask) for the scene of build_scene."""
    from devkit.polygons import analytic_sun_shadow

    direction = np.array(sun.matrix_world)[:3, :3] @ np.array([0.0, 0.0, -1.0])
    shadow = np.zeros((size, size), bool)
    edge = np.full((size, size), np.inf)
    interior = np.zeros((size, size))
    footprint = np.zeros((size, size), bool)
    foot_dist = np.full((size, size), np.inf)
    for obj in casters:
        v = np.array([obj.matrix_world @ p.co for p in obj.data.vertices])
        inside, dist = analytic_sun_shadow(v, direction, size, EXTENT)
        shadow |= inside
        # Outside every hull the union's outline is the nearest hull's; inside, the largest
        # distance to a containing hull's outline (exact while the hulls do not overlap).
        edge = np.minimum(edge, np.where(inside, np.inf, dist))
        interior = np.maximum(interior, np.where(inside, dist, 0.0))
        top, tdist = analytic_sun_shadow(v, np.array([0.0, 0.0, -1.0]), size, EXTENT)
        footprint |= top
        foot_dist = np.minimum(foot_dist, tdist)
    edge = np.where(shadow, interior, edge)
    ground = ~footprint & (foot_dist >= 1.0)
    return shadow, edge, ground


class Stats:
    def __init__(self, path):
        self.path = Path(path)
        self.path.write_text("")
        os.environ["LUCENT_STATS"] = str(self.path)

    def last(self):
        record = json.loads(self.path.read_text().splitlines()[-1])
        passes = record["passes"]
        shadow = [p["ms"] for p in passes if p["name"].startswith("shadow")]
        surface = sum(p["ms"] for p in passes if p["name"].startswith("surface"))
        plan = record.get("plan", "")
        layers = 0
        for part in plan.split("|"):
            for item in part.split("+"):
                item = item.strip()
                if item.startswith("shadow×"):
                    layers = int(item.split("×")[1])
        return {
            "shadow_ms": sum(shadow),
            "shadow_passes": len(shadow),
            "shadow_layers": layers,
            "surface_ms": surface,
            "frame_ms": record["total_ms"],
        }


def render(scene, folder, name="r"):
    from devkit.render_io import render_passes

    return render_passes(scene, folder, name)["Combined"]


def apply(scene, size_px, filter_key, bias_key):
    method, radius = FILTERS[filter_key]
    p = scene.lucent
    p.shadow_map_size = str(size_px)
    p.shadow_filter = method
    p.shadow_kernel_radius = radius
    p.shadow_bias_constant, p.shadow_bias_slope, p.shadow_normal_offset = BIAS[bias_key]


def sweep(sizes, filters, biases, width, folder, stats, repeats=2):
    rows = []
    # Acne scenes first: a lone plane under a grazing sun, where nothing can shadow anything.
    acne = {}
    for zenith in ACNE_ZENITHS:
        scene, _sun, _ = build_scene(width, acne=zenith)
        lit_acne = LIT * math.cos(math.radians(zenith))
        for size_px in sizes:
            for fk in filters:
                for bk in biases:
                    apply(scene, size_px, fk, bk)
                    img = render(scene, folder, "acne")
                    acne[zenith, size_px, fk, bk] = int((img[..., 0] < 0.999 * lit_acne).sum())
    scene, mask, expected = build_sphere(width)
    for size_px in sizes:
        for fk in filters:
            for bk in biases:
                apply(scene, size_px, fk, bk)
                img = render(scene, folder, "sphere")
                acne["sphere", size_px, fk, bk] = int((mask & (img[..., 0] < 0.9 * expected)).sum())
    sphere_pixels = int(mask.sum())
    scene, sun, casters = build_scene(width)
    shadow, edge, ground = exact_masks(sun, casters, width)
    far = ground & (edge > 1.5)
    lit = LIT * math.cos(math.radians(SUN_ZENITH))
    for size_px in sizes:
        for fk in filters:
            apply(scene, size_px, fk, biases[0])
            render(scene, folder)  # warm-up: shader variant, atlas allocation
            group = []
            for bk in biases:
                apply(scene, size_px, fk, bk)
                for _ in range(repeats):
                    img = render(scene, folder)
                    t = stats.last()
                    group.append(t)
                rendered = img[..., 0] < 0.5 * lit
                wrong = (rendered != shadow) & ground
                rows.append(
                    {
                        "size": size_px,
                        "filter": fk,
                        "bias": bk,
                        "far_wrong": int((wrong & far).sum()),
                        "far_lit_should_be_shadow": int((wrong & far & shadow).sum()),
                        "far_shadow_should_be_lit": int((wrong & far & ~shadow).sum()),
                        "all_wrong": int(wrong.sum()),
                        **{f"acne{z:g}": acne[z, size_px, fk, bk] for z in ACNE_ZENITHS},
                        "sphere_acne": acne["sphere", size_px, fk, bk],
                        **t,
                    }
                )
            for key in ("shadow_ms", "surface_ms", "frame_ms"):
                median = statistics.median(g[key] for g in group)
                best = min(g[key] for g in group)
                for r in rows[-len(biases) :]:
                    r[key + "_median"], r[key + "_best"] = median, best
    return rows, {
        "far": int(far.sum()),
        "ground": int(ground.sum()),
        "shadow": int((shadow & ground).sum()),
        "sphere": sphere_pixels,
    }


def shadowed_lights(scene):
    """(lights given shadow layers, lights asking for shadows) in the frame plan of `scene`."""
    from lucent.core.plan import plan_frame
    from lucent.snapshot import SnapshotBuilder
    from lucent.snapshot.builder import render_settings
    from lucent.snapshot.camera import border_rect, camera_from_object, render_size

    depsgraph = bpy.context.evaluated_depsgraph_get()
    width, height = render_size(scene.render)
    rect = border_rect(scene.render, width, height)
    camera = camera_from_object(
        depsgraph, scene.camera.evaluated_get(depsgraph), width, height, rect
    )
    snapshot = SnapshotBuilder().build(depsgraph)
    plan = plan_frame(snapshot, camera, render_settings(scene, depsgraph.view_layer_eval))
    wanted = sum(1 for light in snapshot.lights if light.casts_shadow)
    return len(plan.shadows.first_layer), wanted


def light_scaling(counts, width, map_size, folder, stats, repeats=3):
    from devkit.builders import add_light, look_at_rotation

    rows = []
    for n in counts:
        scene, sun, _casters = build_scene(width)
        bpy.data.objects.remove(sun)
        scene.lucent.shadow_map_size = str(map_size)
        for k in range(n):
            a = 2 * math.pi * k / n + 0.3
            loc = (4.5 * math.cos(a), 4.5 * math.sin(a), 4.0 + 0.5 * (k % 3))
            if k % 2 == 0:
                add_light(
                    "SPOT",
                    energy=800.0,
                    location=loc,
                    rotation=look_at_rotation(loc, (0, 0, 0)),
                    spot_size=math.radians(70),
                    shadow_soft_size=0.0,
                    name=f"Spot{k}",
                )
            else:
                add_light(
                    "POINT", energy=800.0, location=loc, shadow_soft_size=0.0, name=f"Point{k}"
                )
        bpy.context.view_layer.update()
        render(scene, folder, "lights")  # warm-up
        runs = []
        for _ in range(repeats):
            render(scene, folder, "lights")
            runs.append(stats.last())
        best = min(runs, key=lambda r: r["frame_ms"])
        got, wanted = shadowed_lights(scene)
        rows.append({"lights": n, "shadowed": got, "wanted": wanted, **best})
    return rows


def other_load():
    try:
        return os.getloadavg()[0]
    except OSError:
        return float("nan")


def tables(rows, lights, px, args):
    out = []
    out.append(
        f"Scene: {args.size}x{args.size} px top view of {EXTENT:g} units, sun {SUN_ZENITH:g} deg "
        f"from the zenith; {px['ground']} ground pixels, {px['shadow']} of them in the exact "
        f"shadow, {px['far']} farther than 1.5 px from its outline. Acne plane: sun "
        f"{' and '.join(f'{z:g}' for z in ACNE_ZENITHS)} deg from the zenith. Sphere: radius {SPHERE_RADIUS:g}, sun {SPHERE_ZENITH:g} deg from "
        f"the zenith, {px['sphere']} pixels with N.L > 0.2 that must be fully lit.\n"
    )
    n = 2 * len(BIAS)
    out.append(f"### Time by map size and filter (ms; best / median of {n} warm renders)\n")
    out.append("| map | filter | shadow ms | surface ms | frame ms |")
    out.append("|---:|---|---:|---:|---:|")
    seen = set()
    for r in rows:
        key = (r["size"], r["filter"])
        if key in seen:
            continue
        seen.add(key)
        out.append(
            f"| {r['size']} | {r['filter']} | "
            + " | ".join(
                f"{r[k + '_best']:.1f} / {r[k + '_median']:.1f}"
                for k in ("shadow_ms", "surface_ms", "frame_ms")
            )
            + " |"
        )
    out.append("\n### Misclassified ground pixels and acne, by bias preset\n")
    out.append(
        "far: > 1.5 px from the exact outline (lit-that-should-be-shadow / "
        "shadow-that-should-be-lit); all: every ground pixel; acne: pixels (of "
        f"{args.size * args.size}) darker than 99.9 % of lit on the lone plane, by the sun's "
        "angle from the zenith; sphere acne: of the sphere's must-be-lit pixels, those darker than "
        "90 % of the exact N.L shading.\n"
    )
    out.append(
        "| map | filter | bias (const/slope/normal) | far (L/S) | all | "
        + " | ".join(f"acne {z:g}" for z in ACNE_ZENITHS)
        + " | sphere acne |"
    )
    out.append("|---:|---|---|---:|---:|" + "---:|" * (len(ACNE_ZENITHS) + 1))
    for r in rows:
        out.append(
            f"| {r['size']} | {r['filter']} | {r['bias']} | {r['far_wrong']} "
            f"({r['far_lit_should_be_shadow']}/{r['far_shadow_should_be_lit']}) | "
            f"{r['all_wrong']} | "
            + " | ".join(str(r[f"acne{z:g}"]) for z in ACNE_ZENITHS)
            + f" | {r['sphere_acne']} |"
        )
    out.append("\n### Many shadowed lights (spots and points alternating)\n")
    out.append(
        f"Map {args.lights_map}, filter PCF r=1, {args.size}x{args.size} px; best of 3 warm "
        "renders.\n"
    )
    out.append(
        "| lights | lights given shadows | shadow layers | shadow passes | shadow ms | "
        "surface ms | frame ms |"
    )
    out.append("|---:|---:|---:|---:|---:|---:|---:|")
    for r in lights:
        out.append(
            f"| {r['lights']} | {r['shadowed']} of {r['wanted']} | {r['shadow_layers']} | {r['shadow_passes']} | "
            f"{r['shadow_ms']:.1f} | {r['surface_ms']:.1f} | {r['frame_ms']:.1f} |"
        )
    return "\n".join(out)


def plot(rows, lights, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8))
    default = next(iter(BIAS))
    filters = list(dict.fromkeys(r["filter"] for r in rows))
    for fk in filters:
        sel = [r for r in rows if r["filter"] == fk and r["bias"] == default]
        axes[0].plot(
            [r["frame_ms_best"] for r in sel],
            [max(r["all_wrong"], 0.5) for r in sel],
            "o-",
            label=fk,
        )
        for r in sel:
            axes[0].annotate(str(r["size"]), (r["frame_ms_best"], max(r["all_wrong"], 0.5)))
    axes[0].set_xlabel("frame ms (best of the warm renders)")
    axes[0].set_ylabel("misclassified ground pixels (all)")
    axes[0].set_yscale("log")
    axes[0].set_title("time vs error, default bias (labels: map size)")
    axes[0].legend(fontsize=8)

    sizes = sorted({r["size"] for r in rows})
    width = 0.8 / len(BIAS)
    for k, bk in enumerate(BIAS):
        far = [
            sum(r["far_wrong"] for r in rows if r["size"] == s and r["bias"] == bk) for s in sizes
        ]
        acne = [
            sum(
                r[f"acne{z:g}"] + (r["sphere_acne"] if z == ACNE_ZENITHS[0] else 0)
                for r in rows
                for z in ACNE_ZENITHS
                if r["size"] == s and r["bias"] == bk
            )
            for s in sizes
        ]
        x = np.arange(len(sizes)) + k * width
        axes[1].bar(x, np.maximum(far, 0.5), width, label=f"{bk}")
        axes[1].scatter(x, np.maximum(acne, 0.5), marker="x", color="k")
    axes[1].set_xticks(np.arange(len(sizes)) + 0.4 - width / 2, [str(s) for s in sizes])
    axes[1].set_yscale("log")
    axes[1].set_xlabel("map size")
    axes[1].set_ylabel("pixels (summed over filters)")
    axes[1].set_title("bias: far misclassified (bars), acne plane+sphere (x)")
    axes[1].legend(fontsize=7)

    n = [r["lights"] for r in lights]
    axes[2].plot(n, [r["frame_ms"] for r in lights], "o-", label="frame")
    axes[2].plot(n, [r["shadow_ms"] for r in lights], "s-", label="shadow passes")
    axes[2].plot(n, [r["surface_ms"] for r in lights], "^-", label="surface")
    axes[2].set_xscale("log", base=2)
    axes[2].set_xlabel("shadowed lights")
    axes[2].set_ylabel("ms")
    axes[2].set_title("many lights")
    axes[2].legend(fontsize=8)
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="map sizes 512 and 2048 only")
    parser.add_argument("--size", type=int, default=512, help="image width = height (px)")
    parser.add_argument("--lights-map", type=int, default=2048)
    parser.add_argument("--png", default=str(ROOT / "docs" / "shadow_costs.png"))
    parser.add_argument("--json", default=None)
    args = parser.parse_args(argv)

    load_lucent()
    start, load_start = time.perf_counter(), other_load()
    sizes = (512, 2048) if args.quick else (512, 1024, 2048, 4096)
    counts = (1, 2, 4, 8, 16)
    with tempfile.TemporaryDirectory() as tmp:
        stats = Stats(Path(tmp) / "stats.jsonl")
        rows, counts_px = sweep(sizes, list(FILTERS), list(BIAS), args.size, tmp, stats)
        lights = light_scaling(counts, args.size, args.lights_map, tmp, stats)
    elapsed = time.perf_counter() - start
    print(tables(rows, lights, counts_px, args))
    print(
        f"\nrun time {elapsed:.0f} s; load average {load_start:.2f} at start, "
        f"{other_load():.2f} at end (2 CPUs)"
    )
    plot(rows, lights, args.png)
    print(f"plot: {args.png}")
    if args.json:
        Path(args.json).write_text(json.dumps({"sweep": rows, "lights": lights}, indent=1))


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else sys.argv[1:])
