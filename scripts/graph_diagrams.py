"""Print the frame graphs of docs/ARCHITECTURE.md as Mermaid: the built-in demo scene planned
as a plain frame (no shadows) and as built (three shadowed lights, the Z pass on).

    .venv/bin/python scripts/graph_diagrams.py [--samples 2]

Planning needs no GPU: this builds the snapshot and the camera as a render does and calls
lucent.core.plan.plan_frame, then prints each graph's one-line description and diagram.
"""

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from devkit.load import load_lucent  # noqa: E402


def graphs(samples):
    import bpy

    load_lucent()
    from lucent.core.plan import plan_frame
    from lucent.demo_scene import build_demo_scene
    from lucent.snapshot import SnapshotBuilder
    from lucent.snapshot.builder import render_settings
    from lucent.snapshot.camera import border_rect, camera_from_object, render_size

    scene = build_demo_scene()
    scene.lucent.aa_samples = samples
    out = {}
    for label, shadows, depth in (("plain frame", False, False), ("shadowed", True, True)):
        for obj in scene.objects:
            if obj.type == "LIGHT":
                obj.data.use_shadow = shadows
        scene.view_layers[0].use_pass_z = depth
        depsgraph = bpy.context.evaluated_depsgraph_get()
        width, height = render_size(scene.render)
        camera = camera_from_object(
            depsgraph,
            scene.camera.evaluated_get(depsgraph),
            width,
            height,
            border_rect(scene.render, width, height),
        )
        snapshot = SnapshotBuilder().build(depsgraph)
        settings = render_settings(scene, depsgraph.view_layer_eval)
        out[label] = plan_frame(snapshot, camera, settings)
    return out


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--samples", type=int, default=2, help="AA samples (8 by default in Lucent)"
    )
    args = parser.parse_args(argv)
    for label, graph in graphs(args.samples).items():
        print(f"## {label}: {graph.describe()}\n")
        print("```mermaid")
        print(graph.diagram())
        print("```\n")


if __name__ == "__main__":
    main(sys.argv[1:])
