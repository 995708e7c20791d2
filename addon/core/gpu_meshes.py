"""Meshes on the GPU: one vertex buffer per mesh, one batch per material range.

Kept between frames and redraws by mesh key, so an unchanged mesh is uploaded once.
"""

import gpu
import numpy as np

_FORMAT = None


def _vertex_format():
    global _FORMAT
    if _FORMAT is None:
        fmt = gpu.types.GPUVertFormat()
        fmt.attr_add(id="position", comp_type="F32", len=3, fetch_mode="FLOAT")
        fmt.attr_add(id="normal", comp_type="F32", len=3, fetch_mode="FLOAT")
        fmt.attr_add(id="uv", comp_type="F32", len=2, fetch_mode="FLOAT")
        _FORMAT = fmt
    return _FORMAT


class GpuMesh:
    def __init__(self, mesh):
        corners = len(mesh.positions)
        vbo = gpu.types.GPUVertBuf(_vertex_format(), corners)
        vbo.attr_fill("position", mesh.positions)
        vbo.attr_fill("normal", mesh.normals)
        uvs = mesh.uvs if mesh.uvs is not None else np.zeros((corners, 2), np.float32)
        vbo.attr_fill("uv", uvs)
        self.vbo = vbo
        self.batches = []  # [(slot, batch, triangle_count)]
        for slot, first, count in mesh.material_ranges:
            ibo = gpu.types.GPUIndexBuf(type="TRIS", seq=mesh.triangles[first : first + count])
            self.batches.append((slot, gpu.types.GPUBatch(type="TRIS", buf=vbo, elem=ibo), count))


class GpuMeshCache:
    def __init__(self):
        self._meshes = {}
        self.uploaded_count = 0

    def get(self, mesh) -> GpuMesh:
        gpu_mesh = self._meshes.get(mesh.key)
        if gpu_mesh is None:
            gpu_mesh = GpuMesh(mesh)
            self._meshes[mesh.key] = gpu_mesh
            self.uploaded_count += 1
        return gpu_mesh

    def keep_only(self, keys):
        for key in set(self._meshes) - set(keys):
            del self._meshes[key]

    def clear(self):
        self._meshes.clear()
