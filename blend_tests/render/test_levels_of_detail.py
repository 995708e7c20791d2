"""Object > Lucent Level of Detail (core/level_of_detail.py): an object small on screen is
drawn, and casts its shadow, with its lower-detail mesh: the frame is the frame of that mesh
in its place, bit for bit; near, the object's own."""

import json

import bmesh
import bpy

from devkit import builders as b
from devkit.render_io import render_passes


def _sphere_data(name, segments, rings):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bm.loops.layers.uv.new("UVMap")
    bmesh.ops.create_uvsphere(bm, u_segments=segments, v_segments=rings, radius=1.0, calc_uvs=True)
    b.canonical_order(bm)
    bm.to_mesh(mesh)
    bm.free()
    return mesh


def _scene(distance):
    scene = b.empty_scene(96, 64)
    material = b.diffuse_material(color=(0.7, 0.4, 0.2))
    b.add_plane(size=40.0, material=b.diffuse_material("Ground"))
    sphere = b.add_sphere(radius=1.0, segments=64, rings=32, location=(0.0, 0.0, 1.0))
    sphere.data.materials.append(material)
    low = _sphere_data("Low", 8, 4)
    low.materials.append(material)
    sphere.lucent.lod_mesh = low
    sphere.lucent.lod_screen_size = 0.25
    b.add_light("SUN", energy=3.0, rotation=(0.6, 0.2, 0.0), use_shadow=True)
    eye = (0.0, -distance, 0.4 * distance)
    b.add_camera(location=eye, rotation=b.look_at_rotation(eye, (0.0, 0.0, 1.0)))
    scene.lucent.aa_samples = 4
    return scene, sphere, low


def _render(scene, tmp_path, name, stats):
    image = render_passes(scene, tmp_path, name)["Combined"]
    return image, json.loads(stats.read_text().splitlines()[-1])


def test_a_far_object_is_drawn_with_its_lower_detail(tmp_path, monkeypatch):
    stats = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats))
    scene, sphere, low = _scene(30.0)
    lod, lod_stats = _render(scene, tmp_path, "lod", stats)
    assert lod_stats["lower_detail"] == 1
    detailed = sphere.data
    sphere.lucent.lod_mesh = None
    full, full_stats = _render(scene, tmp_path, "full", stats)
    assert full_stats["triangles"] > lod_stats["triangles"]
    sphere.data = low  # the lower detail in the object's place
    swapped, swapped_stats = _render(scene, tmp_path, "swapped", stats)
    assert (lod == swapped).all() and swapped_stats["triangles"] == lod_stats["triangles"]
    assert abs(full - lod).max() > 1e-3  # the two meshes differ on screen at all
    sphere.data = detailed


def test_a_near_object_keeps_its_own_mesh(tmp_path, monkeypatch):
    stats = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats))
    scene, sphere, _low = _scene(5.0)
    near, near_stats = _render(scene, tmp_path, "near", stats)
    assert near_stats["lower_detail"] == 0
    sphere.lucent.lod_mesh = None
    assert (near == _render(scene, tmp_path, "own", stats)[0]).all()


def test_geometry_an_object_makes_keeps_its_own_mesh(tmp_path):
    """A lower detail is the object's: the meshes its geometry nodes instance on points are
    not drawn with it. The lower detail is the user's own mesh, read with the tangents a
    normal map asks for, which are freed after (it is left as it was)."""
    from devkit.normal_map_scene import normal_image, normal_mapped_material
    from lucent.snapshot import SnapshotBuilder

    scene, sphere, low = _scene(30.0)
    sphere.data.materials[0] = low.materials[0] = normal_mapped_material(normal_image(), 1.0)
    points = b.add_plane(size=1.0, name="Points", location=(3.0, 0.0, 0.0))
    points.modifiers.new("Instances", "NODES").node_group = b.instance_on_points_group(sphere)
    points.lucent.lod_mesh = low
    snap = SnapshotBuilder().build(bpy.context.evaluated_depsgraph_get())
    emitted = [i for i in snap.instances if i.name == "Points"]
    assert len(emitted) == 4 and all(i.lod == () for i in emitted)
    (lod,) = [i.lod for i in snap.instances if i.name == sphere.name]
    assert lod[0][0] == "lod" and snap.meshes[lod[0]].tangents is not None
    assert not any(abs(v) > 0.0 for v in low.loops[0].tangent)


def test_the_object_panel_draws_the_level_of_detail():
    from types import SimpleNamespace

    import lucent.ui as ui
    from devkit.panels import PanelRecorder

    scene, sphere, _low = _scene(5.0)
    body = []
    ui.LUCENT_PT_object_lod.draw(
        SimpleNamespace(layout=PanelRecorder(body)), SimpleNamespace(scene=scene, object=sphere)
    )
    assert body[:2] == ["lod_mesh", "lod_screen_size"]
