"""Render a fixed set of Lucent pictures to 32-bit EXR, or compare two such sets.

A refactor must not change what Lucent renders: render the set before and after, compare.

    .venv/bin/python scripts/picture_check.py render DIR      # every scene -> DIR/<name>.exr
    .venv/bin/python scripts/picture_check.py compare OLD NEW  # per picture: bitwise or max |d|

The set: the demo scene (with Z), the lighting-model gallery, every shading method, a frame
past the unrolled-light limit, the shadow filters and methods galleries, the Cycles-agreement
scenes (each light type, shadows on and off, 1 and 8 AA samples, world ambient) and the
camera-framing cases. `compare` exits 1 when a picture differs by more than --tolerance.
"""

import argparse
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]


def _scenes():
    """name -> a function building the scene (Blender data only, so old and new trees agree)."""
    import bpy
    from gallery import build as build_model_gallery
    from shadow_gallery import METHOD_PANELS, PANELS
    from shadow_gallery import build_scene as build_shadow_gallery

    from devkit import comparison_scene as comparison
    from devkit import framing_scene as framing
    from devkit.builders import add_camera, add_light, add_sphere, empty_scene

    def demo():
        from lucent.demo_scene import build_demo_scene

        scene = build_demo_scene()
        scene.render.resolution_x, scene.render.resolution_y = 240, 135
        scene.render.resolution_percentage = 100
        scene.view_settings.view_transform = "Standard"
        scene.view_layers[0].use_pass_z = True
        return scene

    def models():
        return build_model_gallery((480, 80), 4)

    def shading(method, half=False):
        def build():
            scene = build_model_gallery((480, 80), 2)
            for mat in bpy.data.materials:
                if mat.lucent.use_lucent_settings:
                    mat.lucent.shading_method = method
                    mat.lucent.per_vertex_half_vector = half
            return scene

        return build

    def many_lights():
        scene = empty_scene(96, 64)
        add_sphere(radius=1.0, segments=48, rings=24, smooth=True)
        for i in range(20):
            angle = 2.0 * math.pi * i / 20
            add_light(
                "POINT", 30.0, (3 * math.cos(angle), 3 * math.sin(angle), 1.0 + 0.1 * i)
            ).data.use_shadow = False
        add_camera(location=(0, -4, 0.5), rotation=(math.radians(85), 0, 0))
        return scene

    def shadow_panel(panel):
        label, method, kernel, soft, shadow_method = panel

        def build():
            scene, spot = build_shadow_gallery(160, 120, 512, 0.25)
            bpy.data.objects["Plane"].lucent.shadow_receiver = True
            scene.lucent.shadow_method = shadow_method
            scene.lucent.shadow_filter = method
            scene.lucent.shadow_kernel_radius = kernel
            spot.data.shadow_soft_size = 0.25 if soft else 0.0
            return scene

        return label.split()[0] + shadow_method, build

    def agreement(light=None, world=None, aa=1, shadows=False):
        def build():
            kw = {"objects": "sphere"} if world is not None else {}
            scene = comparison.build_scene(
                "LUCENT", light=light, world=world, shadows=shadows, **kw
            )
            scene.lucent.aa_samples = aa
            return scene

        return build

    def framing_case(case):
        def build():
            width, height, camera, render = framing.CASES[case]
            return framing.build_scene("LUCENT", width, height, camera, render)

        return build

    scenes = {"demo": demo, "models": models, "many_lights": many_lights}
    for method in ("FLAT", "GOURAUD", "HYBRID"):
        scenes[f"shading_{method.lower()}"] = shading(method)
    scenes["shading_half_vector"] = shading("PER_PIXEL", half=True)
    for panel in (*PANELS, *METHOD_PANELS):
        name, build = shadow_panel(panel)
        scenes[f"shadows_{name.lower()}"] = build
    for case, (light, _samples) in comparison.LIGHT_CASES.items():
        for aa in (1, 8):
            scenes[f"agreement_{case}_aa{aa}"] = agreement(light, aa=aa)
        scenes[f"agreement_{case}_shadows"] = agreement(light, aa=8, shadows=True)
    scenes["agreement_world"] = agreement(world=comparison.WORLD)
    for case in framing.CASES:
        scenes[f"framing_{case}"] = framing_case(case)
    return scenes


def render_all(folder: Path, only=None):
    from devkit.load import load_lucent

    load_lucent()
    from devkit.render_io import render_passes

    folder.mkdir(parents=True, exist_ok=True)
    for name, build in _scenes().items():
        if only and name not in only:
            continue
        scene = build()
        passes = render_passes(scene, folder / "tmp", name)
        import numpy as np

        np.savez(folder / f"{name}.npz", **passes)
        print(f"{name}: {passes['Combined'].shape[1]}x{passes['Combined'].shape[0]}", flush=True)


def compare(old: Path, new: Path, tolerance: float) -> int:
    import numpy as np

    worst, failed = 0.0, []
    names = sorted(p.stem for p in old.glob("*.npz"))
    for name in names:
        path = new / f"{name}.npz"
        if not path.exists():
            failed.append(name)
            print(f"{name}: missing")
            continue
        a, b = np.load(old / f"{name}.npz"), np.load(path)
        lines = []
        for key in a.files:
            x, y = a[key], b[key] if key in b.files else None
            if y is None or x.shape != y.shape:
                lines.append(f"{key} missing or reshaped")
                failed.append(name)
                continue
            diff = float(np.abs(x.astype(np.float64) - y).max()) if x.size else 0.0
            scale = max(float(np.abs(x).max()), 1e-30)
            worst = max(worst, diff / scale)
            lines.append(f"{key} {'bitwise' if np.array_equal(x, y) else f'max {diff:.3g}'}")
            if diff > tolerance * scale:
                failed.append(name)
        print(f"{name}: " + ", ".join(lines))
    print(f"{len(names)} pictures, worst relative difference {worst:.3g}, {len(failed)} failed")
    return 1 if failed else 0


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("render")
    r.add_argument("folder")
    r.add_argument("--only", nargs="*")
    c = sub.add_parser("compare")
    c.add_argument("old")
    c.add_argument("new")
    c.add_argument("--tolerance", type=float, default=1e-6, help="of the picture's peak")
    args = parser.parse_args(argv)
    if args.command == "render":
        render_all(Path(args.folder), args.only)
        return 0
    return compare(Path(args.old), Path(args.new), args.tolerance)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
