"""Environment-mapped bump mapping against the exact reflection (thesis 7.1.2; issue 9,
point 5): a mirror sphere (Glossy BSDF, roughness 0, white) with a smooth tangent-space
normal map under a bundled HDRI, which Cycles reflects exactly, and the same material drawn
by Lucent's thesis models with only the environment mapping on (diffuse weight 0, no
specular model, reflectivity 1)."""

import math

import bpy
import numpy as np

from .builders import add_camera, add_sphere, empty_scene, node_material
from .world_scene import set_world_hdri

BUMPS = 6  # bumps along each of U and V
SLOPE = 0.35  # the height field's largest slope (tangent-space x, y of the normal)


def bump_normal_image(size=128):
    """Normals of h = sin(2 pi k u) sin(2 pi k v), slopes scaled to at most SLOPE, 16-bit."""
    image = bpy.data.images.new("Bumps", size, size, alpha=True, float_buffer=True)
    image.colorspace_settings.name = "Non-Color"
    t = (np.arange(size) + 0.5) / size * 2.0 * math.pi * BUMPS
    su, sv = np.meshgrid(np.sin(t), np.sin(t), indexing="xy")
    cu, cv = np.meshgrid(np.cos(t), np.cos(t), indexing="xy")
    dx, dy = -SLOPE * cu * sv, -SLOPE * su * cv
    n = np.stack([dx, dy, np.ones_like(dx)], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    pixels = np.ones((size, size, 4))
    pixels[..., :3] = 0.5 * n + 0.5
    image.pixels.foreach_set(pixels.astype(np.float32).ravel())
    return image


def mirror_material(image, environment="REFLECT", scale=1.0 / math.pi):
    mat = node_material("Mirror")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.remove(nodes["Principled BSDF"])
    glossy = nodes.new("ShaderNodeBsdfGlossy")
    glossy.inputs["Roughness"].default_value = 0.0
    glossy.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    links.new(glossy.outputs["BSDF"], nodes["Material Output"].inputs["Surface"])
    if image is not None:
        tex = nodes.new("ShaderNodeTexImage")
        tex.image = image
        normal_map = nodes.new("ShaderNodeNormalMap")
        links.new(tex.outputs["Color"], normal_map.inputs["Color"])
        links.new(normal_map.outputs["Normal"], glossy.inputs["Normal"])
    settings = mat.lucent
    settings.use_lucent_settings = True
    settings.diffuse_weight = 0.0
    settings.specular_model = "NONE"
    settings.environment_mapping = environment
    settings.reflectivity = 1.0
    settings.embm_scale = scale
    return mat


def embm_scene(engine, environment="REFLECT", bumped=True, scale=1.0 / math.pi, size=(96, 96)):
    scene = empty_scene(*size, engine=engine)
    set_world_hdri(scene, "forest")
    # Environment mapping reads the world's maps, which hold what a sun taken out of the HDRI
    # leaves (the sun is then a light, reflected by the lighting model's highlight): the
    # thesis's lookup is measured against the whole environment.
    scene.world.sun_threshold = 0.0
    image = bump_normal_image() if bumped else None
    sphere = add_sphere(
        radius=1.0,
        segments=96,
        rings=48,
        smooth=True,
        material=mirror_material(image, environment, scale),
    )
    sphere.pass_index = 1
    add_camera(location=(0.0, -4.0, 0.0), rotation=(math.pi / 2, 0.0, 0.0), lens=60.0)
    scene.view_layers[0].use_pass_object_index = True
    return scene
