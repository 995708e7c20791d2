"""Render the thesis's figure: the eight lighting models side by side on spheres.

    python scripts/gallery.py [--out docs/gallery_models.png] [--size 1600x260] [--samples 8]

Each sphere is lit by the same key point light and a dim fill sun; the label under each
sphere names its model. Diffuse models use a plain orange; specular models put a white
highlight on a darker plastic base (the thesis's "plastic": coloured diffuse, white highlight).
"""

import argparse
import math
import sys
from pathlib import Path

sys.path[:0] = [str(Path(__file__).resolve().parent), str(Path(__file__).resolve().parent.parent)]

import bmesh  # noqa: E402
import bpy  # noqa: E402

from devkit.builders import canonical_order, node_material  # noqa: E402
from devkit.load import load_lucent  # noqa: E402

MODELS = [
    ("Lambert", dict(diffuse_model="LAMBERT")),
    ("Oren-Nayar", dict(diffuse_model="OREN_NAYAR", roughness=0.8)),
    ("Minnaert", dict(diffuse_model="MINNAERT", minnaert_m=1.6)),
    ("Phong", dict(specular_model="PHONG", exponent=40.0)),
    ("Blinn-Phong", dict(specular_model="BLINN_PHONG", exponent=160.0)),
    ("Schlick", dict(specular_model="SCHLICK", exponent=40.0)),
    ("Ward iso", dict(specular_model="WARD_ISO", ward_sigma=0.15)),
    (
        "Ward aniso",
        dict(
            specular_model="WARD_ANISO",
            ward_sigma_x=0.08,
            ward_sigma_y=0.4,
            anisotropy_direction=(0.0, 0.0, 1.0),
        ),
    ),
]


def _sphere(name, x, material):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_uvsphere(bm, u_segments=96, v_segments=48, radius=1.0)
    for face in bm.faces:
        face.smooth = True
    canonical_order(bm)
    bm.to_mesh(mesh)
    bm.free()
    mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    obj.location = (x, 0.0, 0.0)
    bpy.context.scene.collection.objects.link(obj)


def _label(text, x):
    curve = bpy.data.curves.new(f"label {text}", "FONT")
    curve.body = text
    curve.align_x = "CENTER"
    curve.size = 0.32
    obj = bpy.data.objects.new(f"label {text}", curve)
    obj.location = (x, -1.2, -1.6)
    obj.rotation_euler = (math.radians(90), 0, 0)
    mat = node_material(f"label {text}")
    mat.diffuse_color = (0.9, 0.9, 0.9, 1.0)
    mat.node_tree.nodes.remove(mat.node_tree.nodes["Principled BSDF"])
    curve.materials.append(mat)
    bpy.context.scene.collection.objects.link(obj)


def build(size, samples):
    bpy.ops.wm.read_homefile(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "LUCENT"
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.view_settings.view_transform = "Standard"
    scene.lucent.aa_samples = samples
    spacing = 2.4
    for i, (name, settings) in enumerate(MODELS):
        x = (i - (len(MODELS) - 1) / 2) * spacing
        mat = node_material(name)
        mat.lucent.use_lucent_settings = True
        specular = settings.get("specular_model", "NONE") != "NONE"
        mat.diffuse_color = (0.5, 0.12, 0.04, 1) if specular else (0.8, 0.35, 0.1, 1)
        mat.node_tree.nodes["Principled BSDF"].inputs[
            "Base Color"
        ].default_value = mat.diffuse_color
        mat.lucent.specular_weight = 0.6
        for key, value in settings.items():
            setattr(mat.lucent, key, value)
        _sphere(name, x, mat)
        _label(name, x)
    key = bpy.data.objects.new("Key", bpy.data.lights.new("Key", "POINT"))
    key.data.energy = 4000.0
    key.location = (-4.0, -8.0, 6.0)
    fill = bpy.data.objects.new("Fill", bpy.data.lights.new("Fill", "SUN"))
    fill.data.energy = 0.4
    fill.rotation_euler = (math.radians(-60), 0, math.radians(30))
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    cam.data.type = "ORTHO"
    cam.data.ortho_scale = spacing * len(MODELS)
    cam.location = (0.0, -10.0, -0.3)
    cam.rotation_euler = (math.radians(90), 0, 0)
    for obj in (key, fill, cam):
        scene.collection.objects.link(obj)
    scene.camera = cam
    world = bpy.data.worlds.new("World")
    world.color = (0.02, 0.02, 0.025)
    scene.world = world
    return scene


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    root = Path(__file__).resolve().parent.parent
    parser.add_argument("--out", default=str(root / "docs" / "gallery_models.png"))
    parser.add_argument("--size", default="1600x260")
    parser.add_argument("--samples", type=int, default=8)
    args = parser.parse_args(argv)
    load_lucent()
    width, height = (int(v) for v in args.size.lower().split("x"))
    scene = build((width, height), args.samples)
    scene.render.image_settings.file_format = "PNG"
    scene.render.filepath = str(Path(args.out).resolve())
    bpy.ops.render.render(write_still=True)
    print(args.out)


if __name__ == "__main__":
    main()
