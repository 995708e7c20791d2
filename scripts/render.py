"""Render a .blend file (or the built-in demo scene) with Lucent through the bpy module.

The twin of `blender -b FILE.blend -E LUCENT -a` for machines without a Blender binary:

    python scripts/render.py FILE.blend [--frames A-B] [--out DIR]
    python scripts/render.py --demo [--out DIR]
"""

import argparse
import sys
import time
from pathlib import Path

sys.path[:0] = [str(Path(__file__).resolve().parent.parent), str(Path(__file__).resolve().parent)]

import bpy  # noqa: E402

from devkit.load import load_lucent  # noqa: E402


def parse_frames(text, scene):
    if text is None:
        return [scene.frame_current] if scene is not None else [1]
    first, _, last = text.partition("-")
    first, last = int(first), int(last or first)
    if last < first:
        raise SystemExit(f"--frames {text}: the last frame is before the first")
    return list(range(first, last + 1))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("blend", nargs="?", help=".blend file to render")
    parser.add_argument("--demo", action="store_true", help="build the built-in demo scene")
    parser.add_argument("--frames", help="frame range A-B (default: the current frame)")
    parser.add_argument("--out", default="out", help="output folder (default: out)")
    parser.add_argument("--format", default="PNG", choices=["PNG", "OPEN_EXR"])
    args = parser.parse_args(argv)
    if bool(args.blend) == args.demo:
        parser.error("give a .blend file or --demo")

    lucent = load_lucent()
    if args.demo:
        from lucent.demo_scene import build_demo_scene

        scene = build_demo_scene()
        name = "demo"
        frames = parse_frames(args.frames, None)
    else:
        path = Path(args.blend)
        if not path.is_file():
            parser.error(f"{path} is not a file")
        bpy.ops.wm.open_mainfile(filepath=str(path), load_ui=False)
        lucent = load_lucent()
        scene = bpy.context.scene
        name = path.stem
        frames = parse_frames(args.frames, scene)
    scene.render.engine = "LUCENT"
    scene.render.image_settings.file_format = args.format
    if args.format == "OPEN_EXR":
        scene.render.image_settings.color_depth = "32"
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    extension = ".png" if args.format == "PNG" else ".exr"
    del lucent

    for i, frame in enumerate(frames, 1):
        scene.frame_set(frame)
        target = out / f"{name}_{frame:04d}{extension}"
        scene.render.filepath = str(target)
        start = time.perf_counter()
        try:
            bpy.ops.render.render(write_still=True)
        except RuntimeError as exc:
            print(f"frame {frame} ({i}/{len(frames)}): FAILED: {exc}", flush=True)
            return 1
        print(
            f"frame {frame} ({i}/{len(frames)}): {target} " f"{time.perf_counter() - start:.2f} s",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
