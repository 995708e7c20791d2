"""Meshes on the GPU: one vertex buffer per attribute, one batch per material range.

One buffer per attribute makes each fill a straight copy of a contiguous array (an interleaved
buffer is filled by strided writes, ~1.7x slower for a million triangles); the shader sees
the same three attributes either way.

Kept between frames and redraws by mesh key, so an unchanged mesh is uploaded once.
"""

import gpu
import numpy as np

from ..limits import EXTRA_UV_MAPS_MAX
from .keyed_cache import KeyedGpuCache

_ATTRIBUTES = (
    ("position", 3),
    ("normal", 3),
    ("uv", 2),
    ("face_normal", 3),
    ("tangent", 4),
    ("color", 4),
    ("generated", 3),
    *((f"uv_{k}", 2) for k in range(1, EXTRA_UV_MAPS_MAX + 1)),
)
_FORMATS = {}


def _vertex_format(name, length):
    fmt = _FORMATS.get(name)
    if fmt is None:
        fmt = gpu.types.GPUVertFormat()
        fmt.attr_add(id=name, comp_type="F32", len=length, fetch_mode="FLOAT")
        _FORMATS[name] = fmt
    return fmt


class GpuMesh:
    def __init__(self, mesh):
        corners = len(mesh.positions)
        uvs = mesh.uvs if mesh.uvs is not None else np.zeros((corners, 2), np.float32)
        data = {
            "position": mesh.positions,
            "normal": mesh.normals,
            "uv": uvs,
            "face_normal": mesh.face_normals,
            "tangent": mesh.tangents,  # MikkTSpace tangent + bitangent sign, for normal maps
            "color": mesh.colors,  # a Color Attribute, where a material reads one
            "generated": mesh.generated,  # texture-space positions, where a material reads them
            # The materials' other UV maps, where they name any.
            **{f"uv_{k + 1}": uv for k, uv in enumerate(mesh.extra_uvs)},
        }
        self.vbos = []
        for name, length in _ATTRIBUTES:
            if data.get(name) is None:
                continue  # face normals, tangents, colours only where a material needs them
            vbo = gpu.types.GPUVertBuf(_vertex_format(name, length), corners)
            vbo.attr_fill(name, data[name])
            self.vbos.append(vbo)
        self.batches = []  # [(slot, batch, triangle_count)]
        for slot, first, count in mesh.material_ranges:
            ibo = gpu.types.GPUIndexBuf(type="TRIS", seq=mesh.triangles[first : first + count])
            batch = gpu.types.GPUBatch(type="TRIS", buf=self.vbos[0], elem=ibo)
            for vbo in self.vbos[1:]:
                batch.vertbuf_add(vbo)
            self.batches.append((slot, batch, count))


class GpuMeshCache(KeyedGpuCache):
    def __init__(self):
        super().__init__(GpuMesh)
