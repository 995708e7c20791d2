"""Lucent's shadow filters side by side on one small scene -> docs/shadow_filters.png.

Panels (each WIDTH x HEIGHT, 1 AA sample so the filter alone smooths the edges): NONE,
PCF (r = 1), POISSON (r = 2), PCSS (the spot's radius RADIUS). One spot light with shadows
over a cube, a sphere and a tall box on a ground plane, a dim grey world. Below each panel
a 3x nearest-neighbour zoom of the same shadow edge. Labels are drawn with matplotlib.

    .venv/bin/python scripts/shadow_gallery.py [--size 400x300] [--map 1024] [--radius 0.25]
                                               [--png docs/shadow_filters.png]
"""

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from devkit.display import to_display_bytes  # noqa: E402
from devkit.load import load_lucent  # noqa: E402

PANELS = (  # label, shadow_filter, kernel radius, light radius used, shadow method
    ("NONE", "NONE", 1, False, "MAP"),
    ("PCF r=1", "PCF", 1, False, "MAP"),
    ("POISSON r=2", "POISSON", 2, False, "MAP"),
    ("PCSS", "PCSS", 1, True, "MAP"),
)
# --methods: the three shadow methods on the same scene (the ground marked as the planar
# receiver; planar shadows fall on it only).
METHOD_PANELS = (
    ("Shadow map, PCF r=1", "PCF", 1, False, "MAP"),
    ("Shadow volumes", "NONE", 1, False, "VOLUME"),
    ("Planar (ground only)", "NONE", 1, False, "PLANAR"),
)


def build_scene(width, height, map_size, radius):
    from devkit.builders import (
        add_camera,
        add_cube,
        add_light,
        add_plane,
        add_sphere,
        diffuse_material,
        empty_scene,
        look_at_rotation,
        set_world_color,
    )

    scene = empty_scene(width, height)
    set_world_color(scene, (0.03, 0.03, 0.035))
    scene.lucent.aa_samples = 1
    scene.lucent.shadow_map_size = str(map_size)
    add_plane(size=14.0, material=diffuse_material("Ground", color=(0.8, 0.8, 0.8)))
    add_cube(
        size=1.0,
        material=diffuse_material("Red", color=(0.8, 0.25, 0.2)),
        location=(-1.2, 0.3, 0.5),
        rotation=(0.0, 0.0, 0.5),
    )
    add_sphere(
        radius=0.6,
        material=diffuse_material("Blue", color=(0.2, 0.35, 0.8)),
        location=(0.9, -0.4, 0.9),
        smooth=True,
    )
    add_cube(
        size=1.0,
        material=diffuse_material("Green", color=(0.25, 0.7, 0.3)),
        location=(0.4, 1.4, 1.0),
        scale=(0.25, 0.25, 2.0),
    )
    light_location = (-2.5, -3.0, 5.0)
    spot = add_light(
        "SPOT",
        energy=1500.0,
        location=light_location,
        rotation=look_at_rotation(light_location, (0.3, 0.6, 0.0)),
        spot_size=math.radians(85),
        spot_blend=0.2,
        shadow_soft_size=radius,
    )
    camera_location = (5.5, -6.0, 4.5)
    add_camera(location=camera_location, rotation=look_at_rotation(camera_location, (0, 0.5, 0.5)))
    bpy.context.view_layer.update()
    return scene, spot


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", default="400x300")
    parser.add_argument("--map", type=int, default=1024, help="shadow map size")
    parser.add_argument("--radius", type=float, default=0.25, help="spot radius for PCSS")
    parser.add_argument("--zoom", default="270,205,110,60", help="zoomed crop x,y,w,h (px)")
    parser.add_argument("--png", default=None)
    parser.add_argument("--methods", action="store_true", help="compare the shadow methods")
    args = parser.parse_args(argv)
    panel_set = METHOD_PANELS if args.methods else PANELS
    default_png = "shadow_methods.png" if args.methods else "shadow_filters.png"
    args.png = args.png or str(ROOT / "docs" / default_png)
    width, height = (int(v) for v in args.size.split("x"))
    zx, zy, zw, zh = (int(v) for v in args.zoom.split(","))

    load_lucent()
    from devkit.render_io import render_passes

    start = time.perf_counter()
    scene, spot = build_scene(width, height, args.map, args.radius)
    panels = []
    with tempfile.TemporaryDirectory() as tmp:
        bpy.data.objects["Plane"].lucent.shadow_receiver = True
        for label, method, kernel, soft, shadow_method in panel_set:
            scene.lucent.shadow_method = shadow_method
            scene.lucent.shadow_filter = method
            scene.lucent.shadow_kernel_radius = kernel
            spot.data.shadow_soft_size = args.radius if soft else 0.0
            rgb = render_passes(scene, tmp, "gallery")["Combined"][..., :3]
            panels.append((label, to_display_bytes(rgb)))
    elapsed = time.perf_counter() - start

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    zoom = 3
    crops = [
        np.kron(img[zy : zy + zh, zx : zx + zw], np.ones((zoom, zoom, 1), np.uint8))
        for _, img in panels
    ]
    gap = 6
    full_row = np.full((height, len(panels) * (width + gap) - gap, 3), 255, np.uint8)
    zoom_row = np.full((zh * zoom, full_row.shape[1], 3), 255, np.uint8)
    for k, ((_, img), crop) in enumerate(zip(panels, crops, strict=True)):
        x0 = k * (width + gap)
        full_row[:, x0 : x0 + width] = img
        zoom_row[:, x0 : x0 + min(width, crop.shape[1])] = crop[:, :width]
        # Mark the zoomed region on the full panel.
        full_row[zy, x0 + zx : x0 + zx + zw] = (255, 200, 0)
        full_row[zy + zh - 1, x0 + zx : x0 + zx + zw] = (255, 200, 0)
        full_row[zy : zy + zh, x0 + zx] = (255, 200, 0)
        full_row[zy : zy + zh, x0 + zx + zw - 1] = (255, 200, 0)
    label_h = 28
    image = np.concatenate(
        [
            np.full((label_h, full_row.shape[1], 3), 255, np.uint8),
            full_row,
            np.full((gap, full_row.shape[1], 3), 255, np.uint8),
            zoom_row,
        ]
    )
    dpi = 100
    fig = plt.figure(figsize=(image.shape[1] / dpi, image.shape[0] / dpi), dpi=dpi)
    fig.figimage(image, 0, 0)
    for k, (label, _) in enumerate(panels):
        text = label + (f" (radius {args.radius:g})" if panel_set[k][3] else "")
        fig.text(
            (k * (width + gap) + width / 2) / image.shape[1],
            1.0 - (label_h / 2) / image.shape[0],
            text,
            ha="center",
            va="center",
            fontsize=12,
        )
    Path(args.png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.png, dpi=dpi)
    print(
        f"{len(panels)} renders of {width}x{height}, shadow map {args.map}: {elapsed:.1f} s; "
        f"saved {args.png}"
    )


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else sys.argv[1:])
