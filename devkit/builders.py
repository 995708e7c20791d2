"""Small scene builders for tests (the renderer never sees these, only Blender data)."""

import math

import bmesh
import bpy
import numpy as np


def canonical_order(bm):
    """Sort a BMesh's vertices and faces by position: bmesh.ops builds them in an order that
    changes between processes (its loops' order with it), and corner order changes the float
    rounding of interpolation, so without this two runs of one script differ by ~1e-6.
    The same as addon/demo_scene.py's: devkit also builds scenes where Lucent is the installed
    extension (blend_tests/render/install_and_render.py), so it must not load the source tree."""
    for seq, key in (
        (bm.verts, lambda v: tuple(v.co)),
        (bm.faces, lambda f: tuple(f.calc_center_median())),
    ):
        seq.index_update()
        rank = {e.index: r for r, e in enumerate(sorted(seq, key=key))}
        seq.sort(key=lambda e, rank=rank: rank[e.index])


def eevee_engine() -> str:
    """EEVEE's engine id: BLENDER_EEVEE_NEXT in Blender 4.2-4.5, BLENDER_EEVEE from 5.0."""
    ids = {e.identifier for e in bpy.types.RenderSettings.bl_rna.properties["engine"].enum_items}
    return "BLENDER_EEVEE_NEXT" if "BLENDER_EEVEE_NEXT" in ids else "BLENDER_EEVEE"


EEVEE = eevee_engine()


def empty_scene(width=64, height=64, engine="LUCENT"):
    bpy.ops.wm.read_homefile(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = engine
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    world = bpy.data.worlds.new("World")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    scene.world = world
    return scene


def node_material(name):
    """A new material with Blender's default node tree (Principled BSDF and Material Output):
    5.0 gives one to every new material, 4.2 and 4.5 only once `use_nodes` is set."""
    mat = bpy.data.materials.new(name)
    if mat.node_tree is None:
        mat.use_nodes = True
    return mat


def math_node(tree, operation, a, b=0.0):
    """A Math node of `operation` on `a` and `b` (floats or output sockets) in `tree`: its
    output socket."""
    node = tree.nodes.new("ShaderNodeMath")
    node.operation = operation
    for k, value in enumerate((a, b)):
        if isinstance(value, float):
            node.inputs[k].default_value = value
        else:
            tree.links.new(value, node.inputs[k])
    return node.outputs[0]


def diffuse_material(name="Diffuse", color=(0.8, 0.8, 0.8), principled=False):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    bsdf = nodes["Principled BSDF"]
    if principled:
        bsdf.inputs["Base Color"].default_value = (*color, 1.0)
        bsdf.inputs["Specular IOR Level"].default_value = 0.0
        bsdf.inputs["Roughness"].default_value = 1.0
        return mat
    nodes.remove(bsdf)
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*color, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    mat.node_tree.links.new(diffuse.outputs["BSDF"], nodes["Material Output"].inputs["Surface"])
    return mat


def mesh_object(
    name,
    build,
    material=None,
    location=(0, 0, 0),
    rotation=(0, 0, 0),
    scale=(1, 1, 1),
    smooth=False,
    scene=None,
):
    scene = scene or bpy.context.scene
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bm.loops.layers.uv.new("UVMap")
    build(bm)
    for face in bm.faces:
        face.smooth = smooth
    canonical_order(bm)
    bm.to_mesh(mesh)
    bm.free()
    if material is not None:
        mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    obj.location, obj.rotation_euler, obj.scale = location, rotation, scale
    scene.collection.objects.link(obj)
    return obj


def add_plane(size=2.0, segments=1, **kw):
    """A square of `size` in the XY plane, `segments` quads along each side."""
    return mesh_object(
        kw.pop("name", "Plane"),
        lambda bm: bmesh.ops.create_grid(
            bm, x_segments=segments, y_segments=segments, size=size / 2, calc_uvs=True
        ),
        **kw,
    )


def add_cube(size=1.0, **kw):
    return mesh_object(
        kw.pop("name", "Cube"), lambda bm: bmesh.ops.create_cube(bm, size=size, calc_uvs=True), **kw
    )


def add_sphere(radius=1.0, segments=32, rings=16, **kw):
    return mesh_object(
        kw.pop("name", "Sphere"),
        lambda bm: bmesh.ops.create_uvsphere(
            bm, u_segments=segments, v_segments=rings, radius=radius, calc_uvs=True
        ),
        **kw,
    )


def add_light(
    kind="POINT",
    energy=100.0,
    location=(0, 0, 3),
    rotation=(0, 0, 0),
    color=(1, 1, 1),
    name=None,
    **settings,
):
    light = bpy.data.lights.new(name or kind.title(), kind)
    light.energy = energy
    light.color = color
    for key, value in settings.items():
        if key == "exposure" and not hasattr(light, key):
            continue  # Blender 4.2 lights have no exposure (Lucent and Cycles both read 0)
        setattr(light, key, value)
    obj = bpy.data.objects.new(light.name, light)
    obj.location, obj.rotation_euler = location, rotation
    bpy.context.scene.collection.objects.link(obj)
    return obj


def add_camera(location=(0, 0, 5), rotation=(0, 0, 0), ortho_scale=None, lens=50.0, **settings):
    data = bpy.data.cameras.new("Camera")
    if ortho_scale is not None:
        data.type = "ORTHO"
        data.ortho_scale = ortho_scale
    data.lens = lens
    for key, value in settings.items():
        setattr(data, key, value)
    cam = bpy.data.objects.new("Camera", data)
    cam.location, cam.rotation_euler = location, rotation
    bpy.context.scene.collection.objects.link(cam)
    bpy.context.scene.camera = cam
    return cam


def look_at_rotation(location, target=(0, 0, 0)):
    """Euler rotation pointing an object's -Z at target (Blender camera/light convention)."""
    from mathutils import Vector

    direction = Vector(target) - Vector(location)
    return direction.to_track_quat("-Z", "Y").to_euler()


def degrees(*angles):
    return tuple(math.radians(a) for a in angles)


def set_world_color(scene, color, strength=1.0):
    bg = scene.world.node_tree.nodes["Background"]
    bg.inputs["Color"].default_value = (*color, 1.0)
    bg.inputs["Strength"].default_value = strength


def checker_pixels(size, squares):
    ij = np.indices((size, size)) * squares // size
    return ((ij[0] + ij[1]) % 2).astype(np.float32)


def add_collection_instances(source, transforms, name="Instanced"):
    """`source` moved into a collection of its own (left out of the view layer) and one
    empty instancing that collection per (location, rotation, scale) in `transforms`: what
    scattering or particles give Blender's depsgraph, instances of one object."""
    collection = bpy.data.collections.new(name)
    scene = bpy.context.scene
    scene.collection.children.link(collection)
    for users in list(source.users_collection):
        users.objects.unlink(source)
    collection.objects.link(source)
    bpy.context.view_layer.layer_collection.children[collection.name].exclude = True
    empties = []
    for k, (location, rotation, scale) in enumerate(transforms):
        empty = bpy.data.objects.new(f"{name}.{k}", None)
        empty.instance_type = "COLLECTION"
        empty.instance_collection = collection
        empty.location, empty.rotation_euler, empty.scale = location, rotation, scale
        scene.collection.objects.link(empty)
        empties.append(empty)
    return empties


def instance_on_points_group(instance_object):
    """A geometry-nodes group: an instance of `instance_object` on each of a mesh's points."""
    group = bpy.data.node_groups.new("InstanceOnPoints", "GeometryNodeTree")
    group.interface.new_socket("Geometry", in_out="INPUT", socket_type="NodeSocketGeometry")
    group.interface.new_socket("Geometry", in_out="OUTPUT", socket_type="NodeSocketGeometry")
    nodes, links = group.nodes, group.links
    inp, out = nodes.new("NodeGroupInput"), nodes.new("NodeGroupOutput")
    to_points = nodes.new("GeometryNodeMeshToPoints")
    info = nodes.new("GeometryNodeObjectInfo")
    info.inputs["Object"].default_value = instance_object
    instance = nodes.new("GeometryNodeInstanceOnPoints")
    links.new(inp.outputs[0], to_points.inputs["Mesh"])
    links.new(to_points.outputs["Points"], instance.inputs["Points"])
    links.new(info.outputs["Geometry"], instance.inputs["Instance"])
    links.new(instance.outputs["Instances"], out.inputs[0])
    return group
