"""Bad input gets a clear message and never a crash; the render never modifies the scene."""

import hashlib

import bpy
import numpy as np
import pytest

from devkit.builders import (
    add_camera,
    add_cube,
    add_light,
    add_plane,
    add_sphere,
    diffuse_material,
)
from devkit.render_io import prepare_output, read_output, render_passes
from lucent.core import shader_sources
from lucent.final_render import free_final_renderer


def _value_repr(value):
    if hasattr(value, "__len__") and not isinstance(value, str):
        try:
            return repr([round(float(v), 9) for v in value])
        except (TypeError, ValueError):
            return repr(list(value))
    return repr(value)


def _struct_digest(struct, h, depth=0):
    for prop in struct.bl_rna.properties:
        name = prop.identifier
        # tool_settings: UI tool state (bpy 4.2 crashes reading uv_sculpt.palette headless).
        if name in ("rna_type", "tool_settings") or prop.type == "COLLECTION":
            continue
        try:
            value = getattr(struct, name)
        except (AttributeError, RuntimeError):
            continue
        if prop.type == "POINTER":
            if depth < 2 and value is not None and not isinstance(value, bpy.types.ID):
                _struct_digest(value, h, depth + 1)
            elif isinstance(value, bpy.types.ID):
                h.update(f"{name}->{value.name_full}".encode())
            continue
        h.update(f"{name}={_value_repr(value)}".encode())


def data_digest() -> str:
    """Hash of every datablock's properties, mesh geometry and node trees."""
    h = hashlib.sha256()
    for attr in (
        "objects",
        "meshes",
        "materials",
        "lights",
        "cameras",
        "worlds",
        "scenes",
        "images",
        "collections",
        "node_groups",
    ):
        for block in getattr(bpy.data, attr):
            if getattr(block, "type", None) in ("RENDER_RESULT", "COMPOSITING"):
                continue  # Blender's own "Render Result" image, made by any render
            h.update(f"{attr}:{block.name_full}:{block.is_evaluated}".encode())
            _struct_digest(block, h)
            if isinstance(block, bpy.types.Mesh):
                co = np.empty(len(block.vertices) * 3, np.float32)
                block.vertices.foreach_get("co", co)
                h.update(co.tobytes())
                h.update(str(len(block.loop_triangles)).encode())
            if isinstance(block, bpy.types.Object):
                h.update(np.array(block.matrix_world).tobytes())
            tree = getattr(block, "node_tree", None)
            if tree is not None:
                for node in tree.nodes:
                    h.update(node.name.encode())
                    for socket in node.inputs:
                        if hasattr(socket, "default_value"):
                            h.update(_value_repr(socket.default_value).encode())
    return h.hexdigest()


def test_render_does_not_modify_the_scene(scene, tmp_path):
    add_plane(size=4.0, material=diffuse_material())
    sphere = add_sphere(material=diffuse_material("Red", (0.8, 0.1, 0.1)), smooth=True)
    sphere.modifiers.new("Subdivision", "SUBSURF")
    add_light("SPOT", energy=300, location=(1, 1, 4))
    add_camera(location=(0, -6, 3), rotation=(1.1, 0, 0))
    bpy.context.view_layer.use_pass_z = True
    bpy.context.view_layer.update()
    prepare_output(scene, tmp_path)
    before = data_digest()
    bpy.ops.render.render(write_still=True)
    assert read_output(tmp_path)["Combined"][..., 3].max() == 1.0
    assert data_digest() == before
    sphere.location.x += 0.001  # the digest does see changes
    assert data_digest() != before


def _render_error(scene, tmp_path):
    with pytest.raises(RuntimeError) as info:
        render_passes(scene, tmp_path)
    return str(info.value)


def test_no_camera_is_a_clear_error(scene, tmp_path):
    """Blender refuses before Lucent runs; Lucent's own check covers previews and scripts."""
    add_cube(material=diffuse_material())
    message = _render_error(scene, tmp_path)
    assert "no camera" in message


def test_shader_compile_failure_is_reported_and_recovered(scene, tmp_path, monkeypatch):
    add_plane(material=diffuse_material())
    add_light("SUN")
    add_camera(ortho_scale=2.0)
    free_final_renderer()
    original = shader_sources.read_source("surface/surface_frag.glsl")
    monkeypatch.setitem(
        shader_sources._source_cache,
        "surface/surface_frag.glsl",
        original + "\nthis is not glsl;\n",
    )
    message = _render_error(scene, tmp_path)
    assert "failed to compile" in message and "surface" in message
    monkeypatch.setitem(shader_sources._source_cache, "surface/surface_frag.glsl", original)
    combined = render_passes(scene, tmp_path, "after")["Combined"]
    assert np.isfinite(combined).all() and combined[32, 32, 0] > 0.0


def test_degenerate_input_renders_finite(scene, tmp_path):
    """Zero-scale objects, a light inside a surface, zero-power and black lights: no NaN."""
    add_plane(size=4.0, material=diffuse_material())
    flat = add_cube(material=diffuse_material("Flat"), name="Flat")
    flat.scale = (1.0, 1.0, 0.0)
    add_light("POINT", energy=1000.0, location=(0, 0, 0))  # exactly on the plane
    add_light("SPOT", energy=0.0, location=(0, 0, 1))
    add_light("POINT", energy=50.0, location=(0.5, 0, 0.5), color=(0, 0, 0))
    add_camera(location=(0, 0, 5), ortho_scale=3.0)
    combined = render_passes(scene, tmp_path)["Combined"]
    assert np.isfinite(combined).all() and (combined >= 0).all()
