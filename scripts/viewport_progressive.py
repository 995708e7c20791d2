"""The progressive viewport against a whole frame (docs/BENCHMARKS.md "Viewport"): the demo
scene through its camera, a transform edit (the cube moved) and the first redraw after it,
against a redraw drawing every viewport sample at once (what the viewport did before); then
the process's memory over many redraws, an edit every fourth. Workbench's warm F12 frame of
the same scene is printed beside them. Each redraw ends with its colour read back, which
waits for the GPU.

    .venv/bin/python scripts/viewport_progressive.py [--size 960x540] [--samples 8]
        [--edits 5] [--redraws 1000] [--memory-size 320x180] [--json out.json]
"""

import argparse
import json
import sys
import time
from pathlib import Path
from types import SimpleNamespace

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402

from devkit.gpu_probe import run_on_gpu  # noqa: E402
from devkit.load import load_lucent  # noqa: E402
from devkit.timing import match_samples, warm_engine_seconds  # noqa: E402


def _resident_mib() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def _view(scene, depsgraph, size, turn=0.0):
    """A view through the scene's camera, turned `turn` radians about the vertical."""
    from mathutils import Matrix

    camera = scene.camera.evaluated_get(depsgraph)
    region = SimpleNamespace(width=size[0], height=size[1])
    region_data = SimpleNamespace(
        view_matrix=Matrix.Rotation(turn, 4, "Y") @ camera.matrix_world.normalized().inverted(),
        window_matrix=camera.calc_matrix_camera(depsgraph, x=size[0], y=size[1]),
        view_perspective="CAMERA",
    )
    return region, region_data


def _edit(cube, step):
    cube.location.x = 0.02 * (step % 50)
    bpy.context.view_layer.update()


def _timed_redraw(session, scene, size, *, whole=False, turn=None):
    """(seconds of a depsgraph update, or with `turn` a view turned that much, and a redraw;
    the redraw's samples)."""

    def job():
        depsgraph = bpy.context.evaluated_depsgraph_get()
        region, region_data = _view(scene, depsgraph, size, turn or 0.0)
        start = time.perf_counter()
        if turn is None:
            session.update(depsgraph)
        elif session.snapshot is None:
            session.update(depsgraph)
            start = time.perf_counter()
        if whole:  # every sample in one redraw
            from lucent.snapshot.camera import camera_from_view

            camera = camera_from_view(region_data.view_matrix, region_data.window_matrix, *size)
            output = session.renderer.render(session.snapshot, camera, session.settings)
        else:
            output = session.render_view(depsgraph, region, region_data)
        output.read_color()
        return time.perf_counter() - start, output.stats["samples"]

    return run_on_gpu(job)


def _redraws(session, scene, size, count):
    def job():
        depsgraph = bpy.context.evaluated_depsgraph_get()
        region, region_data = _view(scene, depsgraph, size)
        session.update(depsgraph)
        for _ in range(count):
            session.render_view(depsgraph, region, region_data).read_color()

    run_on_gpu(job)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    size = lambda t: tuple(int(v) for v in t.split("x"))  # noqa: E731
    parser.add_argument("--size", type=size, default=(960, 540))
    parser.add_argument("--samples", type=int, default=8)
    parser.add_argument("--edits", type=int, default=5)
    parser.add_argument("--redraws", type=int, default=1000)
    parser.add_argument("--memory-size", type=size, default=(320, 180))
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    load_lucent()
    from lucent.demo_scene import build_demo_scene
    from lucent.viewport import ViewportSession

    scene = build_demo_scene()
    scene.lucent.viewport_aa_samples = args.samples
    scene.render.resolution_x, scene.render.resolution_y = args.size
    cube = bpy.data.objects["Cube"]

    progressive, whole = ViewportSession(), ViewportSession()
    row = {"size": list(args.size), "samples": args.samples}
    try:
        first, full = [], []
        for step in range(args.edits + 1):  # the first of each is cold (compiles)
            _edit(cube, step)
            first.append(_timed_redraw(progressive, scene, args.size))
            full.append(_timed_redraw(whole, scene, args.size, whole=True))
        row["first_redraw_s"] = min(t for t, _n in first[1:])
        row["first_redraw_samples"] = first[-1][1]
        row["whole_redraw_s"] = min(t for t, _n in full[1:])
        row["whole_redraw_samples"] = full[-1][1]
        row["ratio"] = row["first_redraw_s"] / row["whole_redraw_s"]
        turned, turned_full = [], []
        for step in range(args.edits + 1):  # the view turned: no depsgraph update
            turned.append(_timed_redraw(progressive, scene, args.size, turn=0.002 * (step + 1)))
            turned_full.append(
                _timed_redraw(whole, scene, args.size, whole=True, turn=0.002 * (step + 1))
            )
        row["view_first_redraw_s"] = min(t for t, _n in turned[1:])
        row["view_whole_redraw_s"] = min(t for t, _n in turned_full[1:])
        row["view_ratio"] = row["view_first_redraw_s"] / row["view_whole_redraw_s"]
        print(json.dumps(row), flush=True)

        memory = []
        for done in range(0, args.redraws, 4):
            _edit(cube, done // 4)
            _redraws(progressive, scene, args.memory_size, 4)
            if done % 100 == 0 or done + 4 >= args.redraws:
                memory.append((done + 4, round(_resident_mib(), 1)))
        row["resident_mib"] = memory
        print(json.dumps({"resident_mib": memory}), flush=True)
    finally:
        run_on_gpu(lambda: (progressive.free(), whole.free()))

    match_samples(scene, args.samples)
    row["workbench_s"] = warm_engine_seconds(scene, "BLENDER_WORKBENCH", 2)
    print(
        f"\nfirst redraw after an edit: {row['first_redraw_s'] * 1000:.0f} ms "
        f"({row['first_redraw_samples']} sample); every sample at once: "
        f"{row['whole_redraw_s'] * 1000:.0f} ms ({row['whole_redraw_samples']} samples); "
        f"ratio {row['ratio']:.3f} (target <= 1/8 = 0.125); "
        f"Workbench F12 {row['workbench_s'] * 1000:.0f} ms"
    )
    print(
        f"first redraw after the view turned: {row['view_first_redraw_s'] * 1000:.0f} ms; "
        f"every sample at once: {row['view_whole_redraw_s'] * 1000:.0f} ms; "
        f"ratio {row['view_ratio']:.3f}"
    )
    print(f"resident memory (redraws, MiB): {memory}")
    if args.json:
        args.json.write_text(json.dumps(row, indent=1))


if __name__ == "__main__":
    main()
