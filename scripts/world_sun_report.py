"""Suns inside HDRIs: the shadows of a bundled outdoor HDRI's sun against Cycles, with and
without the sun taken out of the world as a light (world.sun_threshold), with each of Lucent's
occlusions of the rest of the world's light, and EEVEE's.

    .venv/bin/python scripts/world_sun_report.py [--hdris city,sunrise,forest]
        [--cycles-samples 1024] [--eevee] [--time interior,night,city]

Scene and error: devkit/world_sun_scene.py (inside Cycles' shadowed region, and over the
whole frame, mean |dY| / mean Y). Lucent: 8 AA samples at pixel centres, 192 x 128.
--time: the same scene at 960 x 540, 8 AA, warm (devkit/timing.py), under each HDRI with no
sun, one, and World > Sun > Lights 4 (the default), in this process.
"""

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from devkit.load import load_lucent  # noqa: E402

SKY = dict(world_occlusion=True, world_occlusion_method="SKY_MAPS")
SCREEN = dict(world_occlusion=True, world_occlusion_method="SCREEN")
ROWS = {
    "Lucent, no sun (threshold 0)": dict(threshold=0.0),
    "Lucent, Sky Maps occlusion, no sun": dict(threshold=0.0, **SKY),
    "Lucent, sun (threshold 10, the default)": dict(threshold=10.0),
    "Lucent, sun + Screen Space occlusion": dict(threshold=10.0, **SCREEN),
    "Lucent, sun + Sky Maps occlusion": dict(threshold=10.0, **SKY),
}


def _times(hdris):
    import bpy

    import lucent.final_render as fr
    from devkit.timing import warm_render_seconds
    from devkit.world_sun_scene import build

    print("\n| HDRI | no sun | 1 light | Lights 4 (lights made) |\n|---|---|---|---|")
    for hdri in hdris:
        cells = []
        for threshold, count in ((0.0, 1), (10.0, 1), (10.0, 4)):
            scene = build("LUCENT", hdri, size=(960, 540))
            scene.world.sun_threshold = threshold
            scene.lucent.world_suns = count
            scene.lucent.aa_samples = 8
            seconds = warm_render_seconds(4)
            cells.append(f"{seconds:.3f} s")
            made = len(fr.final_renderer().world_bake.suns)
            bpy.ops.wm.read_homefile(use_empty=True)
        print(f"| {hdri} | " + " | ".join(cells) + f" ({made}) |")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hdris", default="city,sunrise,forest")
    parser.add_argument("--cycles-samples", type=int, default=1024)
    parser.add_argument("--eevee", action="store_true")
    parser.add_argument("--time", default="", help="HDRIs to time (none by default)")
    args = parser.parse_args(argv)
    load_lucent()
    if args.time:
        _times(args.time.split(","))
        return
    from devkit.builders import EEVEE
    from devkit.soft_shadow_scene import region_error
    from devkit.world_sun_scene import cycles_reference, frame_error, render_engine

    print("| HDRI | renderer | shadowed region | whole frame |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for hdri in args.hdris.split(","):
            reference, region = cycles_reference(tmp, hdri, args.cycles_samples)
            rows = {label: render_engine(tmp, hdri, **kw) for label, kw in ROWS.items()}
            if args.eevee:
                rows["EEVEE (threshold 10)"] = render_engine(tmp, hdri, EEVEE)
            for label, image in rows.items():
                inside = 100 * region_error(image, reference, region)
                whole = 100 * frame_error(image, reference)
                print(f"| {hdri} | {label} | {inside:.1f} % | {whole:.2f} % |")


if __name__ == "__main__":
    main(sys.argv[1:])
