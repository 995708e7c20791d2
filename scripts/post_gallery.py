"""The post effects side by side, as the thesis's figures show them (docs/POST.md "Gallery"):
devkit/post_scene.py (two emissive spheres over a Lambert floor) with a Lambert sphere and
cube added, 384 x 216 each, Lucent only:

    plain | bloom, thesis | bloom, dual filter | auto exposure | cel bands + outlines
    sepia | depth of field, accumulated | gathered | motion blur, accumulated | reconstructed

    .venv/bin/python scripts/post_gallery.py [docs/gallery_post.png]
"""

import math
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from devkit.load import load_lucent  # noqa: E402

SIZE = (384, 216)
# label: (scene.lucent settings, depth of field, motion blur)
PANELS = (
    ("Plain", {}, False, False),
    ("Bloom, thesis (1/16, 7x7)", {"bloom": True, "bloom_method": "THESIS"}, False, False),
    ("Bloom, dual filter", {"bloom": True, "bloom_strength": 0.3}, False, False),
    ("Auto exposure", {"auto_exposure": True}, False, False),
    ("Cel bands + outlines", {"outline": True}, False, False),
    ("Sepia", {"color_grade": "SEPIA"}, False, False),
    ("DoF, accumulated (64)", {"aa_samples": 64}, True, False),
    ("DoF, gathered (8)", {"dof_method": "GATHER"}, True, False),
    ("Motion blur, accumulated", {"aa_samples": 32}, False, True),
    ("Motion blur, reconstructed", {"motion_blur_method": "RECONSTRUCT"}, False, True),
)


def _scene(settings, dof, motion):
    from devkit.builders import add_cube, add_sphere, diffuse_material
    from devkit.post_scene import build

    scene = build(size=SIZE, moving=motion)
    toon = diffuse_material("Toon", (0.7, 0.35, 0.2))
    toon.lucent.cel_bands = 3 if settings.get("outline") else 0
    add_sphere(
        radius=0.45, segments=48, rings=24, location=(0.2, 1.2, 0.45), material=toon, smooth=True
    )
    add_cube(size=0.6, location=(1.6, 0.6, 0.3), rotation=(0.0, 0.0, 0.5), material=toon)
    scene.lucent.aa_samples = 8
    for key, value in settings.items():
        setattr(scene.lucent, key, value)
    scene.render.use_motion_blur = motion
    if dof:
        d = scene.camera.data.dof
        d.use_dof, d.focus_distance, d.aperture_fstop = True, 4.2, 0.1  # a wide aperture
    return scene


def main(argv):
    path = argv[0] if argv else str(ROOT / "docs" / "gallery_post.png")
    load_lucent()
    import bpy

    from devkit.display import save_panels
    from devkit.render_io import render_passes

    panels = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, settings, dof, motion) in enumerate(PANELS):
            bpy.ops.wm.read_homefile(use_empty=True)
            scene = _scene(settings, dof, motion)
            panels.append((label, render_passes(scene, tmp, f"p{k}")["Combined"]))
    save_panels(path, panels, SIZE, columns=5)
    print(f"gallery: {path} ({math.ceil(len(panels) / 5)} rows)")


if __name__ == "__main__":
    main(sys.argv[1:])
