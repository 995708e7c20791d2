"""Evaluated meshes to corner-expanded NumPy arrays, with foreach_get only (no Python loops)."""

import numpy as np

from ..core.scene_data import MeshData


def _get(collection, attribute, count, width, dtype):
    out = np.empty(count * width, dtype=dtype)
    if count:
        collection.foreach_get(attribute, out)
    return out.reshape(count, width) if width > 1 else out


def _uv_layer(mesh, uv_map):
    layers = mesh.uv_layers
    if uv_map and uv_map in layers:
        return layers[uv_map]
    for layer in layers:
        if layer.active_render:
            return layer
    return layers.active


def extract_mesh(mesh, key, *, uv_map=None, need_tangents=False) -> MeshData:
    n_vertices, n_corners = len(mesh.vertices), len(mesh.loops)
    n_triangles = len(mesh.loop_triangles)
    co = _get(mesh.vertices, "co", n_vertices, 3, np.float32)
    vertex_index = _get(mesh.loops, "vertex_index", n_corners, 1, np.int32)
    positions = co[vertex_index]
    # Corner normals already follow flat/smooth faces, sharp edges and custom normals.
    normals = _get(mesh.corner_normals, "vector", n_corners, 3, np.float32)
    triangles = _get(mesh.loop_triangles, "loops", n_triangles, 3, np.uint32)
    material_index = _get(mesh.loop_triangles, "material_index", n_triangles, 1, np.int32)

    order = np.argsort(material_index, kind="stable")
    triangles = triangles[order]
    slots, first, counts = np.unique(material_index[order], return_index=True, return_counts=True)
    ranges = [(int(s), int(f), int(c)) for s, f, c in zip(slots, first, counts, strict=True)]

    uvs = tangents = None
    layer = _uv_layer(mesh, uv_map) if len(mesh.uv_layers) else None
    if layer is not None:
        uvs = _get(layer.uv, "vector", n_corners, 2, np.float32)
        if need_tangents and n_triangles:
            mesh.calc_tangents(uvmap=layer.name)
            tangents = np.empty((n_corners, 4), dtype=np.float32)
            tangents[:, :3] = _get(mesh.loops, "tangent", n_corners, 3, np.float32)
            tangents[:, 3] = _get(mesh.loops, "bitangent_sign", n_corners, 1, np.float32)

    if n_vertices:
        lo, hi = co.min(axis=0), co.max(axis=0)
    else:
        lo = hi = np.zeros(3, np.float32)
    return MeshData(
        key=key,
        positions=positions,
        normals=normals,
        uvs=uvs,
        tangents=tangents,
        triangles=triangles,
        material_ranges=ranges,
        bounds_min=lo.astype(np.float64),
        bounds_max=hi.astype(np.float64),
    )
