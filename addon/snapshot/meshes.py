"""Evaluated meshes to corner-expanded NumPy arrays, with foreach_get only (no Python loops).

foreach_get is a single memcpy only where RNA can expose the storage as a raw array:
attribute arrays (`position`, `.corner_vert`, `material_index`), corner normals, loop
triangles, loop_triangle_polygons and UV layers. `MeshVertex.co`, `MeshLoop.vertex_index` and
`MeshLoopTriangle.material_index` go through a getter per element, 10-100x slower on a
million-triangle mesh, so they are only the fallbacks.
"""

import numpy as np

from ..core.scene_data import MeshData


def _get(collection, attribute, count, width, dtype):
    out = np.empty(count * width, dtype=dtype)
    if count:
        collection.foreach_get(attribute, out)
    return out.reshape(count, width) if width > 1 else out


def _attribute(mesh, name, domain, data_type, count):
    attribute = mesh.attributes.get(name)
    if (
        attribute is None
        or attribute.domain != domain
        or attribute.data_type != data_type
        or len(attribute.data) != count
    ):
        return None
    return attribute.data


def _positions(mesh, n_vertices):
    data = _attribute(mesh, "position", "POINT", "FLOAT_VECTOR", n_vertices)
    if data is not None:
        return _get(data, "vector", n_vertices, 3, np.float32)
    return _get(mesh.vertices, "co", n_vertices, 3, np.float32)


def _corner_vertices(mesh, n_corners):
    data = _attribute(mesh, ".corner_vert", "CORNER", "INT", n_corners)
    if data is not None:
        return _get(data, "value", n_corners, 1, np.int32)
    return _get(mesh.loops, "vertex_index", n_corners, 1, np.int32)


def _triangle_materials(mesh, n_triangles):
    """Material index per loop triangle, or None where every face uses slot 0."""
    n_faces = len(mesh.polygons)
    data = _attribute(mesh, "material_index", "FACE", "INT", n_faces)
    if data is None:
        if "material_index" in mesh.attributes:  # stored in an unexpected way: ask RNA
            return _get(mesh.loop_triangles, "material_index", n_triangles, 1, np.int32)
        return None  # no attribute: every face is slot 0
    face_material = _get(data, "value", n_faces, 1, np.int32)
    triangle_face = _get(mesh.loop_triangle_polygons, "value", n_triangles, 1, np.int32)
    return np.take(face_material, triangle_face)


def _material_ranges(triangles, material_index):
    """Triangles sorted by material slot (stable) and [(slot, first, count)] per slot."""
    n = len(triangles)
    if n == 0:
        return triangles, []
    if material_index is None:
        return triangles, [(0, 0, n)]
    if np.any(material_index[1:] < material_index[:-1]):
        order = np.argsort(material_index, kind="stable")
        triangles = triangles[order]
        material_index = material_index[order]
    first = np.flatnonzero(material_index[1:] != material_index[:-1]) + 1
    first = np.concatenate(([0], first))
    counts = np.diff(np.append(first, n))
    ranges = [(int(material_index[f]), int(f), int(c)) for f, c in zip(first, counts, strict=True)]
    return triangles, ranges


def _uv_layer(mesh, uv_map):
    layers = mesh.uv_layers
    if uv_map and uv_map in layers:
        return layers[uv_map]
    for layer in layers:
        if layer.active_render:
            return layer
    return layers.active


def _corner_face_normals(mesh, n_corners):
    """Each corner's polygon normal (flat shading evaluates lighting with it)."""
    n_faces = len(mesh.polygons)
    face_normals = _get(mesh.polygon_normals, "vector", n_faces, 3, np.float32)
    loop_totals = _get(mesh.polygons, "loop_total", n_faces, 1, np.int32)
    corner_face = np.repeat(np.arange(n_faces), loop_totals)
    if len(corner_face) != n_corners:
        raise ValueError("mesh polygons do not cover its corners")
    return np.take(face_normals, corner_face, axis=0)


def _color_attribute(mesh, name, vertex_index, n_corners):
    """(corners, 4) scene-linear colours of the colour attribute `name` ("": the render one),
    point or corner domain; None where the mesh has none."""
    attributes = mesh.color_attributes
    if not len(attributes):
        return None
    if name:
        attribute = attributes.get(name)
    else:
        index = attributes.render_color_index
        attribute = attributes[index] if 0 <= index < len(attributes) else attributes[0]
    if attribute is None or attribute.domain not in ("POINT", "CORNER"):
        return None
    values = _get(attribute.data, "color", len(attribute.data), 4, np.float32)  # linear
    return np.take(values, vertex_index, axis=0) if attribute.domain == "POINT" else values


def _generated(mesh, positions):
    """Cycles' generated coordinates (the orco attribute): the position in the mesh's texture
    space, (P - (location - size)) / (2 size); Blender keeps the auto texture space's size
    nonzero."""
    location = np.asarray(mesh.texspace_location, np.float32)
    size = np.asarray(mesh.texspace_size, np.float32)
    size = np.where(size != 0.0, size, np.float32(1.0))
    return ((positions - (location - size)) / (2.0 * size)).astype(np.float32)


def extract_mesh(
    mesh,
    key,
    *,
    uv_map=None,
    need_tangents=False,
    need_face_normals=False,
    color_attribute=None,
    need_generated=False,
    extra_uv_maps=(),
) -> MeshData:
    n_vertices, n_corners = len(mesh.vertices), len(mesh.loops)
    n_triangles = len(mesh.loop_triangles)
    co = _positions(mesh, n_vertices)
    vertex_index = _corner_vertices(mesh, n_corners)
    positions = np.take(co, vertex_index, axis=0)
    # Corner normals already follow flat/smooth faces, sharp edges and custom normals.
    normals = _get(mesh.corner_normals, "vector", n_corners, 3, np.float32)
    triangles = _get(mesh.loop_triangles, "loops", n_triangles, 3, np.uint32)
    triangles, ranges = _material_ranges(triangles, _triangle_materials(mesh, n_triangles))

    uvs = tangents = None
    layer = _uv_layer(mesh, uv_map) if len(mesh.uv_layers) else None
    if layer is not None:
        uvs = _get(layer.uv, "vector", n_corners, 2, np.float32)
        if need_tangents and n_triangles:
            mesh.calc_tangents(uvmap=layer.name)
            tangents = np.empty((n_corners, 4), dtype=np.float32)
            tangents[:, :3] = _get(mesh.loops, "tangent", n_corners, 3, np.float32)
            tangents[:, 3] = _get(mesh.loops, "bitangent_sign", n_corners, 1, np.float32)

    # Other UV maps the materials name; one the mesh lacks reads as zero, as in Cycles.
    extra_uvs = tuple(
        _get(mesh.uv_layers[name].uv, "vector", n_corners, 2, np.float32)
        if name in mesh.uv_layers
        else np.zeros((n_corners, 2), np.float32)
        for name in extra_uv_maps
    )
    face_normals = _corner_face_normals(mesh, n_corners) if need_face_normals else None
    generated = _generated(mesh, positions) if need_generated else None
    colors = None
    if color_attribute is not None:
        colors = _color_attribute(mesh, color_attribute, vertex_index, n_corners)
        if colors is None:  # as Cycles reads a missing attribute: zero
            colors = np.zeros((n_corners, 4), np.float32)

    if n_vertices:
        # Column by column: a reduction over axis 0 of an (n, 3) array is ~10x slower.
        lo = np.array([co[:, k].min() for k in range(3)], dtype=np.float32)
        hi = np.array([co[:, k].max() for k in range(3)], dtype=np.float32)
    else:
        lo = hi = np.zeros(3, np.float32)
    return MeshData(
        key=key,
        positions=positions,
        normals=normals,
        uvs=uvs,
        tangents=tangents,
        face_normals=face_normals,
        triangles=triangles,
        material_ranges=ranges,
        bounds_min=lo.astype(np.float64),
        bounds_max=hi.astype(np.float64),
        colors=colors,
        generated=generated,
        extra_uvs=extra_uvs,
    )
