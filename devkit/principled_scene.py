"""Six Principled BSDF spheres against Cycles (materials issue): dielectrics at roughness
0.2 / 0.5 / 0.9, gold, steel and an emissive sphere, under a point light and a sun, black world.

Each sphere carries its own object index, so per-sphere statistics come from Cycles' (or
EEVEE's) Object Index pass; the comparison is the mean |dY| / mean Y of each sphere's pixels
(Y: Rec. 709 luminance), after growing the silhouettes' edges by 1 px away.
"""

import math

import numpy as np

from .builders import (
    EEVEE,
    add_camera,
    add_light,
    add_sphere,
    empty_scene,
    look_at_rotation,
    node_material,
)
from .comparison_scene import setup_cycles
from .image_masks import dilate
from .render_io import render_passes

SIZE = (288, 64)
# name: Principled inputs (Blender 4.2+ socket names)
SPHERES = {
    "dielectric_r02": {"Base Color": (0.8, 0.15, 0.1, 1.0), "Roughness": 0.2},
    "dielectric_r05": {"Base Color": (0.2, 0.5, 0.8, 1.0), "Roughness": 0.5},
    "dielectric_r09": {"Base Color": (0.3, 0.7, 0.25, 1.0), "Roughness": 0.9},
    "gold": {"Base Color": (1.0, 0.766, 0.336, 1.0), "Metallic": 1.0, "Roughness": 0.3},
    "steel": {"Base Color": (0.56, 0.57, 0.58, 1.0), "Metallic": 1.0, "Roughness": 0.45},
    "emissive": {
        "Base Color": (0.5, 0.5, 0.5, 1.0),
        "Roughness": 0.5,
        "Emission Color": (1.0, 0.5, 0.2, 1.0),
        "Emission Strength": 2.0,
    },
}
# Coat, tints, F82-tint metal, a half-metal and a smooth dielectric.
LAYERED = {
    "coated": {
        "Base Color": (0.7, 0.1, 0.1, 1.0),
        "Roughness": 0.5,
        "Coat Weight": 1.0,
        "Coat Roughness": 0.1,
    },
    "coat_tint": {
        "Base Color": (0.8, 0.8, 0.8, 1.0),
        "Roughness": 0.6,
        "Coat Weight": 0.8,
        "Coat Tint": (0.2, 0.5, 1.0, 1.0),
        "Coat IOR": 1.8,
    },
    "spec_tint": {
        "Base Color": (0.1, 0.1, 0.1, 1.0),
        "Roughness": 0.3,
        "Specular Tint": (1.0, 0.3, 0.1, 1.0),
        "Specular IOR Level": 0.9,
    },
    "metal_f82": {
        "Base Color": (0.9, 0.6, 0.3, 1.0),
        "Metallic": 1.0,
        "Roughness": 0.35,
        "Specular Tint": (0.6, 0.8, 1.0, 1.0),
    },
    "half_metal": {"Base Color": (0.3, 0.6, 0.9, 1.0), "Metallic": 0.5, "Roughness": 0.15},
    "smooth": {"Base Color": (0.5, 0.5, 0.5, 1.0), "Roughness": 0.05, "IOR": 1.45},
}
# Sheen (Cycles' microfiber LTC), anisotropy about the default tangent, rotated, and Diffuse
# Roughness (Oren-Nayar; Blender 4.3+, a Lambert sphere on 4.2).
DETAIL = {
    "sheen": {
        "Base Color": (0.1, 0.1, 0.4, 1.0),
        "Roughness": 0.8,
        "Sheen Weight": 1.0,
        "Sheen Roughness": 0.3,
    },
    "sheen_tint": {
        "Base Color": (0.5, 0.1, 0.1, 1.0),
        "Roughness": 0.6,
        "Sheen Weight": 0.8,
        "Sheen Roughness": 0.7,
        "Sheen Tint": (1.0, 0.8, 0.3, 1.0),
    },
    "aniso_metal": {
        "Base Color": (0.9, 0.9, 0.9, 1.0),
        "Metallic": 1.0,
        "Roughness": 0.35,
        "Anisotropic": 0.8,
    },
    "aniso_rotated": {
        "Base Color": (0.95, 0.64, 0.54, 1.0),
        "Metallic": 1.0,
        "Roughness": 0.3,
        "Anisotropic": 0.6,
        "Anisotropic Rotation": 0.2,
    },
    "aniso_dielectric": {
        "Base Color": (0.1, 0.3, 0.1, 1.0),
        "Roughness": 0.25,
        "Anisotropic": 1.0,
    },
    "sheen_coat": {
        "Base Color": (0.6, 0.6, 0.2, 1.0),
        "Roughness": 0.5,
        "Sheen Weight": 0.5,
        "Coat Weight": 0.5,
    },
    "rough_diffuse": {
        "Base Color": (0.8, 0.5, 0.4, 1.0),
        "Roughness": 0.5,
        "Diffuse Roughness": 1.0,
    },
}
SETS = {"basic": SPHERES, "layered": LAYERED, "detail": DETAIL}
SPACING = 2.3
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])


def principled_material(name, inputs):
    mat = node_material(name)
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    for socket, value in inputs.items():
        if socket in bsdf.inputs:  # Diffuse Roughness: Blender 4.3+
            bsdf.inputs[socket].default_value = value
    if "Emission Strength" in inputs and hasattr(mat, "emission_sampling"):
        # Cycles lights the neighbours with an emissive mesh even at max bounces 0; the
        # reference is direct light from the lamps only.
        mat.emission_sampling = "NONE"
    return mat


def build_scene(engine, size=SIZE, spheres=SPHERES, light_radius=0.0, area_light=None):
    """The spheres in a row under a point light (`light_radius`) and a sun, or under one
    area light (`area_light`: its shape settings, e.g. {"shape": "DISK", "size": 3.0}) where
    the point light was, facing the row's centre."""
    scene = empty_scene(*size, engine=engine)
    names = list(spheres)
    for i, name in enumerate(names):
        x = (i - (len(names) - 1) / 2) * SPACING
        sphere = add_sphere(
            radius=1.0,
            segments=96,
            rings=48,
            location=(x, 0.0, 0.0),
            smooth=True,
            material=principled_material(name, spheres[name]),
            name=name,
        )
        sphere.pass_index = i + 1
        if "Emission Strength" in spheres[name]:
            # Nor do rays from the other spheres see it (max bounces 0 still counts a glossy
            # or diffuse ray that hits an emitter as direct light).
            sphere.visible_diffuse = sphere.visible_glossy = False
    if area_light is not None:
        light = add_light("AREA", energy=6000.0, location=(-3.0, -6.0, 5.0), **area_light)
        light.rotation_euler = look_at_rotation(light.location, (0.0, 0.0, 0.0))
    else:
        add_light("POINT", energy=3000.0, location=(-3.0, -6.0, 5.0), shadow_soft_size=light_radius)
        add_light("SUN", energy=1.5, rotation=(math.radians(50), 0.0, math.radians(-40)), angle=0.0)
    location = (0.0, -16.0, 0.0)
    camera = add_camera(location=location, rotation=look_at_rotation(location, (0, 0, 0)))
    camera.data.type = "ORTHO"
    camera.data.ortho_scale = SPACING * len(names)
    scene.view_layers[0].use_pass_object_index = True
    scene.view_layers[0].use_pass_z = True
    if engine == EEVEE:
        scene.eevee.taa_render_samples = 16
    return scene


def luminance(rgb) -> np.ndarray:
    return rgb[..., :3].astype(np.float64) @ LUMINANCE


def sphere_masks(index_pass, count, erode=1) -> dict:
    index = np.rint(index_pass)
    masks = {}
    for i in range(count):
        inside = index == i + 1
        masks[i] = inside & ~dilate(~inside, erode)
    return masks


def per_sphere_errors(test, reference, index_pass, names) -> dict:
    """name -> mean |Y_test - Y_ref| / mean Y_ref over the sphere's interior pixels."""
    masks = sphere_masks(index_pass, len(names))
    y_test, y_ref = luminance(test), luminance(reference)
    out = {}
    for i, name in enumerate(names):
        m = masks[i]
        out[name] = float(np.abs(y_test[m] - y_ref[m]).mean() / max(y_ref[m].mean(), 1e-12))
    return out


def render_cycles(folder, samples=64, **kw):
    scene = setup_cycles(build_scene("CYCLES", **kw), samples)
    return render_passes(scene, folder, "cycles")


def render_engine(engine, folder, **kw):
    scene = build_scene(engine, **kw)
    if engine == "LUCENT":
        scene.lucent.aa_samples = 1
    return render_passes(scene, folder, engine.lower())


def index_pass(passes):
    index = passes["Object Index"]
    return next(iter(index.values())) if isinstance(index, dict) else index
