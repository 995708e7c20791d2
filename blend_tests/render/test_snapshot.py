"""The scene snapshot: evaluated meshes, instances, normals, UVs, tangents, materials and
visibility, checked on the arrays and on the rendered pixels."""

import math

import bpy
import numpy as np

from devkit.builders import (
    add_camera,
    add_cube,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
    instance_on_points_group,
)
from devkit.render_io import render_passes
from lucent.snapshot import SnapshotBuilder
from lucent.snapshot.meshes import extract_mesh


def snapshot():
    bpy.context.view_layer.update()
    return SnapshotBuilder().build(bpy.context.evaluated_depsgraph_get())


def test_modifiers_are_applied(scene):
    cube = add_cube(material=diffuse_material())
    cube.modifiers.new("Subdivision", "SUBSURF").levels = 2
    snap = snapshot()
    (mesh,) = snap.meshes.values()
    assert mesh.triangle_count == 6 * 16 * 2  # 6 faces, 4x4 quads each after 2 levels
    assert len(mesh.positions) == len(mesh.normals) == mesh.triangle_count // 2 * 4


def test_flat_and_smooth_normals(scene):
    add_sphere(name="Smooth", segments=16, rings=8, smooth=True)
    add_sphere(name="Flat", segments=16, rings=8, smooth=False)
    meshes = {i.name: snap_mesh for i, snap_mesh in _instances_with_meshes(snapshot())}
    smooth, flat = meshes["Smooth"], meshes["Flat"]
    # Flat: the three corners of every triangle share one normal, the face's.
    n = flat.normals[flat.triangles]
    np.testing.assert_allclose(n[:, 0], n[:, 1], atol=1e-6)
    np.testing.assert_allclose(n[:, 0], n[:, 2], atol=1e-6)
    # Smooth: every corner of a vertex has the vertex's normal, close to the radial direction.
    _, vertex = np.unique(smooth.positions.round(6), axis=0, return_inverse=True)
    vertex = vertex.ravel()
    for v in range(vertex.max() + 1):
        corners = smooth.normals[vertex == v]
        np.testing.assert_allclose(corners, np.broadcast_to(corners[0], corners.shape), atol=1e-6)
    unit = smooth.positions / np.linalg.norm(smooth.positions, axis=1, keepdims=True)
    assert np.sum(smooth.normals * unit, axis=1).min() > 0.99
    assert (
        np.sum(flat.normals[flat.triangles[:, 0]] * unit[smooth.triangles[:, 0]], axis=1).min()
        < 0.99
    )


def _instances_with_meshes(snap):
    return [(i, snap.meshes[i.mesh_key]) for i in snap.instances]


def test_material_ranges_and_uvs(scene):
    cube = add_cube(material=diffuse_material("A"))
    cube.data.materials.append(diffuse_material("B"))
    cube.data.polygons[0].material_index = 1
    cube.data.polygons[3].material_index = 1
    snap = snapshot()
    (mesh,) = snap.meshes.values()
    assert mesh.material_ranges == [(0, 0, 8), (1, 8, 4)]
    assert snap.instances[0].materials == ("A", "B")
    assert mesh.uvs is not None and mesh.uvs.shape == (24, 2)
    assert mesh.tangents is None  # no material needs them


def test_tangents_only_on_request(scene):
    plane = add_plane(size=2.0, rotation=(0, 0, math.radians(30)))
    bpy.context.view_layer.update()
    mesh_eval = plane.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    data = extract_mesh(mesh_eval, ("t",), need_tangents=True)
    tangent = data.tangents[:, :3]
    np.testing.assert_allclose(np.linalg.norm(tangent, axis=1), 1.0, atol=1e-5)
    np.testing.assert_allclose(np.sum(tangent * data.normals, axis=1), 0.0, atol=1e-5)
    # MikkTSpace follows +U: on an untransformed grid that is object +X.
    np.testing.assert_allclose(tangent, np.broadcast_to((1, 0, 0), tangent.shape), atol=1e-5)
    assert set(np.unique(data.tangents[:, 3])) <= {-1.0, 1.0}


def test_collection_and_geometry_node_instances(scene, tmp_path):
    source = bpy.data.collections.new("Source")
    cube = add_cube(size=0.5, material=diffuse_material(), name="Instanced")
    scene.collection.objects.unlink(cube)
    source.objects.link(cube)
    for x in (-1.5, 1.5):
        empty = bpy.data.objects.new(f"Instance{x}", None)
        empty.instance_type = "COLLECTION"
        empty.instance_collection = source
        empty.location = (x, 0, 0)
        scene.collection.objects.link(empty)
    points = add_plane(size=1.0, name="Points")
    points.location = (0, 1.5, 0)
    points.modifiers.new("Instances", "NODES").node_group = instance_on_points_group(cube)
    snap = snapshot()
    names = sorted(i.name for i in snap.instances)
    # Two collection instances of the cube; Blender names geometry-node instances after
    # their instancer: the grid's 4 corners, the grid itself replaced by them.
    assert names == ["Instanced"] * 2 + ["Points"] * 4
    # Each instanced mesh is extracted once and shared by its instances.
    for name in ("Instanced", "Points"):
        assert len({i.mesh_key for i in snap.instances if i.name == name}) == 1
    positions = sorted(tuple(np.round(i.matrix_world[:3, 3], 4)) for i in snap.instances)
    assert (-1.5, 0.0, 0.0) in positions and (0.5, 2.0, 0.0) in positions
    add_light("SUN")
    add_camera(location=(0, 0, 10), ortho_scale=6.0)
    scene.render.film_transparent = True
    alpha = render_passes(scene, tmp_path)["Combined"][..., 3]
    # 6 cubes of 0.5 m seen from above at 64 px / 6 m: each ~5.3 px square.
    assert 6 * 4.5**2 < alpha.sum() < 6 * 6.0**2


def test_visibility_hide_render_camera_ray_and_holdout(scene, tmp_path):
    add_plane(size=6.0, material=diffuse_material(), name="Ground")
    hidden = add_cube(location=(-1.5, 0, 1), material=diffuse_material("H"), name="Hidden")
    hidden.hide_render = True
    no_camera = add_cube(location=(0, 0, 1), material=diffuse_material("N"), name="NoCam")
    no_camera.visible_camera = False
    holdout = add_cube(location=(1.5, 0, 1), material=diffuse_material("O"), name="Holdout")
    holdout.is_holdout = True
    add_light("SUN", energy=2.0)
    add_camera(location=(0, 0, 10), ortho_scale=6.0)
    scene.render.film_transparent = True
    combined = render_passes(scene, tmp_path)["Combined"]
    ground = combined[32, 5]
    assert ground[3] == 1.0 and ground[0] > 0.3
    column = {"Hidden": 16, "NoCam": 32, "Holdout": 48}
    np.testing.assert_allclose(combined[32, column["Hidden"]], ground, rtol=1e-6)
    # Camera ray visibility off: not seen, but (as in Cycles) it still casts its shadow on
    # the ground below it, where the black world leaves nothing.
    np.testing.assert_array_equal(combined[32, column["NoCam"]], (0.0, 0.0, 0.0, 1.0))
    np.testing.assert_array_equal(combined[32, column["Holdout"]], 0.0)  # a hole in the film


def test_particle_instances(scene, tmp_path):
    emitter = add_plane(size=2.0, name="Emitter")
    cube = add_cube(size=0.2, material=diffuse_material(), name="Particle")
    cube.location = (0, 0, -50)  # the original sits far away; only its instances are seen
    system = emitter.modifiers.new("Particles", "PARTICLE_SYSTEM").particle_system
    settings = system.settings
    settings.count = 12
    settings.frame_start = settings.frame_end = 1
    settings.physics_type = "NO"
    settings.render_type = "OBJECT"
    settings.instance_object = cube
    settings.particle_size = 1.0
    emitter.show_instancer_for_render = emitter.show_instancer_for_viewport = False
    bpy.context.view_layer.update()
    snap = SnapshotBuilder().build(bpy.context.evaluated_depsgraph_get())
    particles = [i for i in snap.instances if i.name == "Particle"]
    assert len(particles) == 12 + 1  # the instances and the original cube
    assert "Emitter" not in {i.name for i in snap.instances}  # "Show Emitter" off
    assert len({i.mesh_key for i in particles}) == 1
