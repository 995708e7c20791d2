"""The built-in demo scene, made in code: a ground plane, three objects, three light types."""

import math

import bmesh
import bpy
import numpy as np


def canonical_order(bm):
    """Sort a BMesh's vertices and faces by position: bmesh.ops builds them in an order that
    changes between processes (its loops' order with it), and corner order changes the float
    rounding of interpolation, so without this two runs of one script differ by ~1e-6."""
    for seq, key in (
        (bm.verts, lambda v: tuple(v.co)),
        (bm.faces, lambda f: tuple(f.calc_center_median())),
    ):
        seq.index_update()
        rank = {e.index: r for r, e in enumerate(sorted(seq, key=key))}
        seq.sort(key=lambda e, rank=rank: rank[e.index])


def _mesh_object(name, build, material, location, smooth=False):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bm.loops.layers.uv.new("UVMap")
    build(bm)
    if smooth:
        for face in bm.faces:
            face.smooth = True
    canonical_order(bm)
    bm.to_mesh(mesh)
    bm.free()
    mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    obj.location = location
    bpy.context.scene.collection.objects.link(obj)
    return obj


def _principled(name, color, image=None):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*color, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.5
    if image is not None:
        tex = mat.node_tree.nodes.new("ShaderNodeTexImage")
        tex.image = image
        mat.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    return mat


def _checker_image(size=256, squares=8):
    image = bpy.data.images.new("LucentChecker", size, size, alpha=True, float_buffer=True)
    ij = np.indices((size, size)) * squares // size
    light = ((ij[0] + ij[1]) % 2).astype(np.float32)
    pixels = np.ones((size, size, 4), np.float32)
    pixels[..., 0] = 0.05 + 0.75 * light
    pixels[..., 1] = 0.05 + 0.65 * light
    pixels[..., 2] = 0.08 + 0.45 * light
    image.pixels.foreach_set(pixels.ravel())
    image.pack()
    return image


def _light(name, kind, energy, location, rotation=(0.0, 0.0, 0.0), **settings):
    light = bpy.data.lights.new(name, kind)
    light.energy = energy
    for key, value in settings.items():
        setattr(light, key, value)
    obj = bpy.data.objects.new(name, light)
    obj.location = location
    obj.rotation_euler = rotation
    bpy.context.scene.collection.objects.link(obj)
    return obj


def build_demo_scene(scene=None):
    """Empty the file and build the demo scene; returns the scene."""
    bpy.ops.wm.read_homefile(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "LUCENT"
    scene.render.resolution_x, scene.render.resolution_y = 960, 540
    scene.view_settings.view_transform = "Standard"

    def plane(bm):
        bmesh.ops.create_grid(bm, x_segments=1, y_segments=1, size=6.0, calc_uvs=True)

    def sphere(bm):
        bmesh.ops.create_uvsphere(bm, u_segments=48, v_segments=24, radius=1.0, calc_uvs=True)

    def cube(bm):
        bmesh.ops.create_cube(bm, size=1.4, calc_uvs=True)

    def cone(bm):
        bmesh.ops.create_cone(
            bm, cap_ends=True, segments=40, radius1=0.8, radius2=0.0, depth=1.8, calc_uvs=True
        )

    _mesh_object(
        "Ground", plane, _principled("Checker", (0.8, 0.8, 0.8), _checker_image()), (0, 0, 0)
    )
    _mesh_object("Sphere", sphere, _principled("Red", (0.8, 0.1, 0.08)), (0, 0, 1.0), True)
    cube_obj = _mesh_object("Cube", cube, _principled("Blue", (0.1, 0.25, 0.8)), (2.2, 0.6, 0.7))
    cube_obj.rotation_euler.z = math.radians(25)
    _mesh_object("Cone", cone, _principled("Gold", (0.8, 0.6, 0.15)), (-2.1, 0.4, 0.9), True)

    _light("Sun", "SUN", 2.0, (0, 0, 6), (math.radians(40), 0, math.radians(30)))
    _light("Point", "POINT", 300.0, (-3.0, -2.5, 3.5), shadow_soft_size=0.1)
    _light(
        "Spot",
        "SPOT",
        500.0,
        (3.0, -3.0, 4.0),
        (math.radians(45), 0, math.radians(45)),
        spot_size=math.radians(50),
        spot_blend=0.3,
    )

    cam_data = bpy.data.cameras.new("Camera")
    cam_data.lens = 35
    cam = bpy.data.objects.new("Camera", cam_data)
    cam.location = (0.0, -8.5, 4.2)
    cam.rotation_euler = (math.radians(66), 0, 0)
    scene.collection.objects.link(cam)
    scene.camera = cam

    world = bpy.data.worlds.new("World")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.05, 0.07, 0.1, 1)
    scene.world = world
    bpy.context.view_layer.update()
    return scene
