"""The camera's effects against Cycles (docs/POST.md): depth of field
(devkit/dof_scene.py: f/1.4, spheres before and behind the focus) or motion blur
(devkit/motion_scene.py: a sphere crossing the frame within the shutter), rendered by Cycles
(direct light, the reference), Lucent at several render-sample counts, its real-time mode
(gathered depth of field, reconstructed motion blur) and EEVEE; mean
|dY| / mean Y against Cycles and each one's warm frame, all in this process; then Lucent
without the effect (what it is worth).

    .venv/bin/python scripts/camera_effects_report.py dof|motion [--cycles-samples 1024]
"""

import argparse
import importlib
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

LUMA = np.array([0.2126, 0.7152, 0.0722])
LUCENT_SAMPLES = (16, 64, 256)
# effect: (the scene.lucent setting of its real-time mode, its value, what it does)
REAL_TIME = {
    "dof": ("dof_method", "GATHER", "gathered"),
    "motion": ("motion_blur_method", "RECONSTRUCT", "reconstructed"),
}
# effect: (its devkit scene module, the build switch that turns it off, what Lucent does)
EFFECTS = {
    "dof": ("dof_scene", "use_dof", "jittered aperture"),
    "motion": ("motion_scene", "use_motion_blur", "16 shutter steps"),
}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("effect", choices=sorted(EFFECTS))
    parser.add_argument("--cycles-samples", type=int, default=1024)
    args = parser.parse_args(argv)
    load_lucent()
    import bpy

    from devkit.builders import eevee_engine
    from devkit.comparison_scene import setup_cycles
    from devkit.render_io import render_passes
    from devkit.timing import warm_render_seconds

    module, switch, what = EFFECTS[args.effect]
    build = importlib.import_module(f"devkit.{module}").build
    size = importlib.import_module(f"devkit.{module}").SIZE

    def luma(scene, name, tmp):
        image = render_passes(scene, tmp, name)["Combined"][..., :3] @ LUMA
        return image, warm_render_seconds(2)

    with tempfile.TemporaryDirectory() as tmp:
        reference, cycles_s = luma(
            setup_cycles(build("CYCLES", size), args.cycles_samples), "c", tmp
        )
        bpy.ops.wm.read_homefile(use_empty=True)
        rows = []
        for samples in LUCENT_SAMPLES:
            scene = build("LUCENT", size)
            scene.lucent.aa_samples = samples
            scene.render.filter_size = 0.0
            rows.append((f"Lucent, {what}, {samples} samples", *luma(scene, f"l{samples}", tmp)))
            bpy.ops.wm.read_homefile(use_empty=True)
        # The real-time mode: one frame, gathered (depth of field) or reconstructed (motion).
        method, value, what_rt = REAL_TIME[args.effect]
        for samples in (1, 8):
            scene = build("LUCENT", size)
            scene.lucent.aa_samples = samples
            setattr(scene.lucent, method, value)
            scene.render.filter_size = 0.0
            label = f"Lucent, {what_rt}, {samples} samples"
            rows.append((label, *luma(scene, f"g{samples}", tmp)))
            bpy.ops.wm.read_homefile(use_empty=True)
        scene = build(eevee_engine(), size)
        scene.eevee.taa_render_samples = 64
        rows.append(("EEVEE, 64 samples", *luma(scene, "e", tmp)))
        bpy.ops.wm.read_homefile(use_empty=True)
        scene = build("LUCENT", size, **{switch: False})
        scene.lucent.aa_samples = 64
        scene.render.filter_size = 0.0
        rows.append((f"Lucent without {args.effect}", *luma(scene, "n", tmp)))
        print(f"\nCycles {args.cycles_samples} spp, {size[0]} x {size[1]}: {cycles_s:.2f} s\n")
        print("| renderer | error vs Cycles | warm frame |\n|---|---:|---:|")
        for label, image, seconds in rows:
            error = np.abs(image - reference).mean() / reference.mean()
            print(f"| {label} | {100 * error:.2f} % | {seconds:.3f} s |")


if __name__ == "__main__":
    main(sys.argv[1:])
