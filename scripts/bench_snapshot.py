"""Time extracting ~1 M triangles into a snapshot and uploading them to the GPU (target <= 1 s).

Builds a scene of flat grids with UVs (one 708x708-quad grid by default, 1,002,528 triangles;
`--objects N` splits the same triangle budget over N grids), then renders it with a small
helper RenderEngine (bl_use_gpu_context=True, so Blender creates its GPU context) whose
render() times Lucent's own code:

  extract   SnapshotBuilder().build(depsgraph), as every final render runs it
  stage     GpuMeshCache.get() for every mesh: vertex buffer fill, index buffers, batches
  transfer  one triangle drawn from every batch, then a one-pixel readback: Blender moves a
            buffer to the GPU on its first draw, so this is when the data really goes over
  upload    stage + transfer

Each render makes a fresh render depsgraph, as F12 does; the first render and the median of
all `--reps` renders are reported. With `--lucent-frame` (default) one Lucent frame of the same
scene (960x540, 1 AA sample) is rendered with LUCENT_STATS as a cross-check: its "snapshot"
pass and its first surface pass (upload plus drawing every triangle once).

    python scripts/bench_snapshot.py [--triangles 1000000] [--objects 1] [--reps 3]
                                     [--no-lucent-frame] [--json out.json] [--lucent-root DIR]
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

sys.path[:0] = [str(Path(__file__).resolve().parent.parent), str(Path(__file__).resolve().parent)]

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

TARGET_S = 1.0
_TIMINGS = []  # one dict per helper render


def grid_mesh(name, quads_per_side, size=2.0):
    """A flat grid of quads_per_side^2 quads in the XY plane, with a 0..1 UV map."""
    n = quads_per_side
    xs = np.linspace(-0.5 * size, 0.5 * size, n + 1, dtype=np.float32)
    x, y = np.meshgrid(xs, xs)
    co = np.stack([x.ravel(), y.ravel(), np.zeros(x.size, np.float32)], axis=1)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    v0 = (i * (n + 1) + j).ravel()
    quads = np.stack([v0, v0 + 1, v0 + n + 2, v0 + n + 1], axis=1).astype(np.int32)
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(co))
    mesh.vertices.foreach_set("co", co.ravel())
    mesh.loops.add(quads.size)
    mesh.loops.foreach_set("vertex_index", quads.ravel())
    mesh.polygons.add(len(quads))
    mesh.polygons.foreach_set("loop_start", np.arange(0, quads.size, 4, dtype=np.int32))
    uv = mesh.uv_layers.new(name="UVMap")
    uv.uv.foreach_set("vector", ((co[quads.ravel(), :2] / size) + 0.5).ravel())
    mesh.update()
    return mesh


def build_scene(triangles, objects):
    bpy.ops.wm.read_homefile(use_empty=True)
    scene = bpy.context.scene
    scene.view_settings.view_transform = "Standard"
    quads_per_side = math.ceil(math.sqrt(triangles / 2.0 / objects))
    material = bpy.data.materials.new("Grey")
    side = math.ceil(math.sqrt(objects))
    for k in range(objects):
        mesh = grid_mesh(f"Grid{k}", quads_per_side)
        mesh.materials.append(material)
        obj = bpy.data.objects.new(f"Grid{k}", mesh)
        obj.location = (2.1 * (k % side - 0.5 * (side - 1)), 2.1 * (k // side), 0.0)
        scene.collection.objects.link(obj)
    cam_data = bpy.data.cameras.new("Camera")
    cam = bpy.data.objects.new("Camera", cam_data)
    cam.location = (0.0, -2.5 - 1.5 * side, 1.5 + 1.5 * side)
    cam.rotation_euler = (math.radians(55), 0.0, 0.0)
    scene.collection.objects.link(cam)
    scene.camera = cam
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN"))
    scene.collection.objects.link(sun)
    bpy.context.view_layer.update()
    count = 2 * quads_per_side**2 * objects
    return scene, count, quads_per_side


def _upload_shader():
    import gpu

    info = gpu.types.GPUShaderCreateInfo()
    info.vertex_in(0, "VEC3", "position")
    info.fragment_out(0, "VEC4", "out_color")
    info.vertex_source("void main() { gl_Position = vec4(position * 1e-3, 1.0); }")
    info.fragment_source("void main() { out_color = vec4(1.0); }")
    return gpu.shader.create_from_info(info)


def register_helper_engine():
    import gpu

    from lucent.core.gpu.meshes import GpuMeshCache
    from lucent.snapshot import SnapshotBuilder

    class SnapshotBenchEngine(bpy.types.RenderEngine):
        bl_idname = "LUCENT_SNAPSHOT_BENCH"
        bl_label = "Lucent snapshot benchmark"
        bl_use_gpu_context = True

        def render(self, depsgraph):
            shader = _upload_shader()
            target = gpu.types.GPUTexture((4, 4), format="RGBA8")
            framebuffer = gpu.types.GPUFrameBuffer(color_slots=(target,))

            t0 = time.perf_counter()
            snapshot = SnapshotBuilder().build(depsgraph)
            t1 = time.perf_counter()
            cache = GpuMeshCache()
            gpu_meshes = [cache.get(mesh) for mesh in snapshot.meshes.values()]
            t2 = time.perf_counter()
            with framebuffer.bind():
                for gpu_mesh in gpu_meshes:
                    for _slot, batch, _count in gpu_mesh.batches:
                        batch.draw_range(shader, elem_start=0, elem_count=3)
                framebuffer.read_color(0, 0, 1, 1, 4, 0, "FLOAT")
            t3 = time.perf_counter()
            _TIMINGS.append(
                {
                    "extract_ms": 1000.0 * (t1 - t0),
                    "stage_ms": 1000.0 * (t2 - t1),
                    "transfer_ms": 1000.0 * (t3 - t2),
                    "upload_ms": 1000.0 * (t3 - t1),
                    "total_ms": 1000.0 * (t3 - t0),
                    "meshes": len(snapshot.meshes),
                    "triangles": sum(m.triangle_count for m in snapshot.meshes.values()),
                }
            )
            cache.clear()

    bpy.utils.register_class(SnapshotBenchEngine)
    return SnapshotBenchEngine


def lucent_frame(scene):
    """One Lucent frame at 960x540, 1 AA sample, with LUCENT_STATS: its pass breakdown."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "stats.jsonl"
        os.environ["LUCENT_STATS"] = str(path)
        try:
            scene.render.engine = "LUCENT"
            scene.lucent.aa_samples = 1
            start = time.perf_counter()
            bpy.ops.render.render()
            wall = time.perf_counter() - start
        finally:
            del os.environ["LUCENT_STATS"]
        record = json.loads(path.read_text().splitlines()[-1])
    passes = {p["name"]: p["ms"] for p in record["passes"]}
    return {
        "snapshot_ms": passes["snapshot"],
        "surface0_ms": passes["surface[0]"],
        "snapshot_plus_surface0_ms": passes["snapshot"] + passes["surface[0]"],
        "frame_total_ms": record["total_ms"],
        "render_wall_ms": 1000.0 * wall,
        "triangles": record["triangles"],
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--triangles", type=int, default=1_000_000, help="about this many")
    parser.add_argument("--objects", type=int, default=1, help="grids sharing the triangles")
    parser.add_argument("--reps", type=int, default=3, help="helper renders (3)")
    parser.add_argument("--no-lucent-frame", dest="lucent_frame", action="store_false")
    parser.add_argument("--json", help="write the results to this JSON file")
    parser.add_argument("--lucent-root", help="load Lucent from this source tree instead")
    args = parser.parse_args(argv)
    if args.triangles < 2 or args.objects < 1 or args.reps < 1:
        parser.error("--triangles >= 2, --objects >= 1 and --reps >= 1")

    if args.lucent_root:
        from benchmark import load_lucent_from

        load_lucent_from(args.lucent_root)
    else:
        load_lucent()
    start = time.perf_counter()
    scene, count, quads = build_scene(args.triangles, args.objects)
    print(
        f"scene: {args.objects} grid(s) of {quads}x{quads} quads with UVs, {count:,} triangles, "
        f"{2 * count:,} corners (built in {time.perf_counter() - start:.2f} s)",
        flush=True,
    )
    register_helper_engine()
    scene.render.engine = "LUCENT_SNAPSHOT_BENCH"
    scene.render.resolution_x = scene.render.resolution_y = 4
    scene.render.resolution_percentage = 100
    walls = []
    for rep in range(args.reps):
        start = time.perf_counter()
        bpy.ops.render.render()
        walls.append(1000.0 * (time.perf_counter() - start))
        t = _TIMINGS[-1]
        if t["triangles"] != count:
            raise SystemExit(f"the snapshot holds {t['triangles']} triangles, expected {count}")
        print(
            f"render {rep + 1}: extract {t['extract_ms']:.1f} ms, upload {t['upload_ms']:.1f} ms "
            f"(stage {t['stage_ms']:.1f} + transfer {t['transfer_ms']:.1f}), "
            f"total {t['total_ms']:.1f} ms; render() call {walls[-1]:.0f} ms",
            flush=True,
        )
    keys = ("extract_ms", "stage_ms", "transfer_ms", "upload_ms", "total_ms")
    first = {k: _TIMINGS[0][k] for k in keys}
    median = {k: statistics.median(t[k] for t in _TIMINGS) for k in keys}
    print(
        f"median of {args.reps}: extract {median['extract_ms']:.1f} ms, "
        f"upload {median['upload_ms']:.1f} ms, total {median['total_ms']:.1f} ms"
    )

    frame = None
    if args.lucent_frame:
        scene.render.resolution_x, scene.render.resolution_y = 960, 540
        frame = lucent_frame(scene)
        print(
            f"Lucent frame (960x540, 1 AA, LUCENT_STATS): snapshot {frame['snapshot_ms']:.1f} ms "
            f"+ surface[0] (upload + draw) {frame['surface0_ms']:.1f} ms "
            f"= {frame['snapshot_plus_surface0_ms']:.1f} ms; frame {frame['frame_total_ms']:.0f} ms"
        )

    worst = max(first["total_ms"], median["total_ms"])
    verdict = "PASS" if worst <= 1000.0 * TARGET_S else "FAIL"
    print(
        f"{count:,} triangles extracted + uploaded: first {first['total_ms']:.0f} ms, "
        f"median {median['total_ms']:.0f} ms (target <= {1000.0 * TARGET_S:.0f} ms): {verdict}"
    )
    if args.json:
        record = {
            "triangles": count,
            "objects": args.objects,
            "quads_per_side": quads,
            "reps": args.reps,
            "first": first,
            "median": median,
            "runs": _TIMINGS,
            "render_wall_ms": walls,
            "lucent_frame": frame,
            "target_ms": 1000.0 * TARGET_S,
            "verdict": verdict,
            "cpus": os.cpu_count(),
            "blender": bpy.app.version_string,
            "lucent_root": args.lucent_root,
        }
        Path(args.json).write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
        print(f"wrote {args.json}")
    return 0 if verdict == "PASS" else 1


if __name__ == "__main__":
    sys.exit(main())
