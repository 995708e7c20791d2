"""World-lit test scenes (blend_tests/render/test_world_light.py, scripts/world_report.py):
one of Blender's bundled HDRIs (datafiles/studiolights/world) as the world, through an
Environment Texture, a Mapping's Z rotation and a Strength, lighting Principled spheres."""

import math
from pathlib import Path

import bpy

from .builders import add_camera, add_sphere, empty_scene, node_material

# The same names and folder as lucent.snapshot.world_look's, kept here so that these scene
# builders need no Lucent package loaded (a check of the installed extension builds its scene
# with them; devkit/builders.py is free of it likewise).
STUDIO_HDRIS = ("city", "courtyard", "forest", "interior", "night", "studio", "sunrise", "sunset")


def hdri_path(name) -> str:
    folder = Path(bpy.utils.system_resource("DATAFILES", path="studiolights/world"))
    return str(folder / f"{name}.exr")


def set_world_hdri(scene, name, strength=1.0, rotation_z=0.0):
    """The world: Environment Texture of a bundled HDRI (Mapping rotation about Z, degrees)."""
    tree = scene.world.node_tree
    nodes, links = tree.nodes, tree.links
    background = nodes["Background"]
    env = nodes.new("ShaderNodeTexEnvironment")
    env.image = bpy.data.images.load(hdri_path(name), check_existing=True)
    background.inputs["Strength"].default_value = strength
    links.new(env.outputs["Color"], background.inputs["Color"])
    if rotation_z:
        coords = nodes.new("ShaderNodeTexCoord")
        mapping = nodes.new("ShaderNodeMapping")
        mapping.inputs["Rotation"].default_value[2] = math.radians(rotation_z)
        links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
        links.new(mapping.outputs["Vector"], env.inputs["Vector"])
    return env


# Principled spheres: name -> inputs (Lambert, a rough and a glossy dielectric, gold, rough steel, a
# coated red), as the world issue measured them.
SPHERES = {
    "lambert": {"Base Color": (0.8, 0.8, 0.8, 1.0), "Specular IOR Level": 0.0},
    "rough": {"Base Color": (0.8, 0.8, 0.8, 1.0), "Roughness": 0.9},
    "glossy": {"Base Color": (0.2, 0.4, 0.8, 1.0), "Roughness": 0.2},
    "gold": {"Base Color": (1.0, 0.77, 0.34, 1.0), "Metallic": 1.0, "Roughness": 0.3},
    "steel": {"Base Color": (0.56, 0.57, 0.58, 1.0), "Metallic": 1.0, "Roughness": 0.6},
    "coated": {
        "Base Color": (0.6, 0.05, 0.05, 1.0),
        "Roughness": 0.5,
        "Coat Weight": 1.0,
        "Coat Roughness": 0.05,
    },
}


def hdri_spheres_scene(hdri="studio", spheres=tuple(SPHERES), size=(64, 64), rotation_z=0.0):
    """One sphere per entry of `spheres` in a row under the HDRI, invisible to each other's
    rays; an orthographic camera looking along +Y."""

    def build(engine):
        scene = empty_scene(size[0] * len(spheres), size[1], engine=engine)
        set_world_hdri(scene, hdri, rotation_z=rotation_z)
        for i, name in enumerate(spheres):
            mat = node_material(name)
            bsdf = mat.node_tree.nodes["Principled BSDF"]
            for socket, value in SPHERES[name].items():
                bsdf.inputs[socket].default_value = value
            x = 3.0 * (i - (len(spheres) - 1) / 2)
            sphere = add_sphere(
                radius=1.0, segments=64, rings=32, smooth=True, material=mat, location=(x, 0, 0)
            )
            # Rays from the other spheres do not see it: each is lit by the whole world, so
            # the comparison holds the lighting alone (occlusion is the AO test's).
            sphere.visible_diffuse = sphere.visible_glossy = sphere.visible_shadow = False
            sphere.pass_index = i + 1  # its mask: Cycles' Object Index pass
        add_camera(
            location=(0, -10, 0), rotation=(math.pi / 2, 0, 0), ortho_scale=3.0 * len(spheres)
        )
        if engine == "LUCENT":
            # Lucent's occlusion (off by default) reads the depth, not the objects' ray
            # visibility: it would see the neighbours Cycles' rays pass through.
            scene.lucent.world_occlusion = False
        return scene

    return build


def render_world_pair(build_scene, folder, cycles_samples=256, aa_samples=16, lobe_samples=16):
    """(Cycles' passes, Lucent's Combined) of `build_scene(engine)`, both at pixel centres:
    Cycles' point filter, Lucent's AA samples with filter size 0 (each sample takes other
    directions over the world's lobes; their mean converges as Cycles' samples do). Masks:
    Cycles' Object Index pass (principled_scene.per_sphere_errors)."""
    from .comparison_scene import setup_cycles
    from .render_io import render_passes

    cycles = render_passes(setup_cycles(build_scene("CYCLES"), cycles_samples), folder, "cycles")
    scene = build_scene("LUCENT")
    scene.lucent.aa_samples = aa_samples
    scene.lucent.world_lobe_samples = lobe_samples
    scene.render.filter_size = 0.0
    return cycles, render_passes(scene, folder, "lucent")["Combined"]
