"""Render a .blend file (or the built-in demo scene) with Lucent through the bpy module.

The twin of `blender -b FILE.blend -E LUCENT -a` for machines without a Blender binary: the
scene's frame range (Frame Start to End by Frame Step) unless told otherwise, written where
and as the scene says (Output Properties: the path with its # padding, the file format),
Blender's Overwrite and Placeholders honoured so machines can share a range:

    python scripts/render.py FILE.blend [--frames A-B | --frame N] [--out DIR]
        [--format PNG|OPEN_EXR]
    python scripts/render.py --demo [--out DIR]          # out/demo_0001.png

A progress line a frame (its time and an estimate of what remains) and a summary line at the
end; the exit status is 1 when any frame failed (the others are still rendered).
"""

import argparse
import sys
import time
from pathlib import Path

sys.path[:0] = [str(Path(__file__).resolve().parent.parent), str(Path(__file__).resolve().parent)]

import bpy  # noqa: E402

from devkit.load import load_lucent  # noqa: E402


def parse_frames(frames, frame, scene):
    """The frames to render: --frame N, --frames A-B, else the scene's range and step (the
    demo scene: frame 1)."""
    if frame is not None:
        return [frame]
    if frames is not None:
        first, _, last = frames.partition("-")
        first, last = int(first), int(last or first)
        if last < first:
            raise SystemExit(f"--frames {frames}: the last frame is before the first")
        return list(range(first, last + 1))
    if scene is None:
        return [1]
    return list(range(scene.frame_start, scene.frame_end + 1, max(scene.frame_step, 1)))


def output_path(scene, frame, out, name) -> Path:
    """Where `frame` is written: the scene's output path (its # padding, the format's
    extension) or, with --out, DIR/NAME_####.ext."""
    if out is None:
        return Path(scene.render.frame_path(frame=frame))
    extension = scene.render.file_extension
    return Path(out).resolve() / f"{name}_{frame:04d}{extension}"


def render_frames(scene, frames, out, name) -> tuple:
    """Render `frames`; returns (rendered, skipped, failed frames)."""
    render = scene.render
    rendered, skipped, failed = [], [], []
    # Every frame's file first: rendering sets render.filepath to one of them.
    targets = [output_path(scene, frame, out, name) for frame in frames]
    started = time.perf_counter()
    for i, (frame, target) in enumerate(zip(frames, targets, strict=True), 1):
        progress = f"frame {frame} ({i}/{len(frames)})"
        if target.exists() and not render.use_overwrite:
            print(f"{progress}: {target} exists, skipped (Overwrite is off)", flush=True)
            skipped.append(frame)
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        if render.use_placeholder:  # other machines rendering this range skip it
            target.touch()
        scene.frame_set(frame)
        render.filepath = str(target)
        start = time.perf_counter()
        try:
            bpy.ops.render.render(write_still=True)
        except RuntimeError as exc:
            print(f"{progress}: FAILED: {exc}", flush=True)
            failed.append(frame)
            if render.use_placeholder and target.exists() and target.stat().st_size == 0:
                target.unlink()  # not left as if it were being rendered
            continue
        rendered.append(frame)
        seconds = time.perf_counter() - start
        per_frame = (time.perf_counter() - started) / i
        left = per_frame * (len(frames) - i)
        print(f"{progress}: {target} {seconds:.2f} s, about {left:.0f} s left", flush=True)
    return rendered, skipped, failed


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("blend", nargs="?", help=".blend file to render")
    parser.add_argument("--demo", action="store_true", help="build the built-in demo scene")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--frames", help="frame range A-B (default: the scene's range)")
    group.add_argument("--frame", type=int, help="one frame")
    parser.add_argument("--out", help="output folder (default: the scene's output path)")
    parser.add_argument(
        "--format", choices=["PNG", "OPEN_EXR"], help="file format (default: the scene's)"
    )
    args = parser.parse_args(argv)
    if bool(args.blend) == args.demo:
        parser.error("give a .blend file or --demo")

    load_lucent()
    if args.demo:
        from lucent.demo_scene import build_demo_scene

        scene = build_demo_scene()
        name, out = "demo", args.out or "out"
        frames = parse_frames(args.frames, args.frame, None)
    else:
        path = Path(args.blend)
        if not path.is_file():
            parser.error(f"{path} is not a file")
        bpy.ops.wm.open_mainfile(filepath=str(path), load_ui=False)
        load_lucent()
        scene = bpy.context.scene
        name, out = path.stem, args.out
        frames = parse_frames(args.frames, args.frame, scene)
    scene.render.engine = "LUCENT"
    if args.format or args.demo:
        scene.render.image_settings.file_format = args.format or "PNG"
    if scene.render.image_settings.file_format == "OPEN_EXR" and args.format:
        scene.render.image_settings.color_depth = "32"

    start = time.perf_counter()
    rendered, skipped, failed = render_frames(scene, frames, out, name)
    summary = (
        f"rendered {len(rendered)} of {len(frames)} frames in {time.perf_counter() - start:.1f} s"
    )
    if skipped:
        summary += f", {len(skipped)} skipped (they exist)"
    if failed:
        summary += f", {len(failed)} FAILED: {', '.join(map(str, failed))}"
    print(summary, flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
