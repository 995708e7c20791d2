"""Snapshots made in NumPy, without Blender: planes, boxes, lights and a camera, for the unit
tests of planning (what a frame graph holds for a given scene)."""

import math

import numpy as np

from lucent.core.scene_data import (
    CameraData,
    InstanceData,
    LightData,
    MaterialData,
    MeshData,
    RenderSettings,
    SceneSnapshot,
)
from lucent.core.shadows.map_plan import look_at, perspective

_QUAD = np.array([[0, 1, 2], [0, 2, 3]], np.uint32)


def box_mesh(key, lo=(-0.5, -0.5, -0.5), hi=(0.5, 0.5, 0.5)) -> MeshData:
    """A closed box, one quad (two triangles, four corners) per face, outward normals."""
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    faces = []
    for axis in range(3):
        for side in (0, 1):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            corners = []
            for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = np.where(side, hi, lo).astype(np.float64).copy()
                p[axis] = hi[axis] if side else lo[axis]
                p[u] = hi[u] if a else lo[u]
                p[v] = hi[v] if b else lo[v]
                corners.append(p)
            corners = np.array(corners)
            if not side:
                corners = corners[::-1]
            faces.append(corners)
    positions = np.concatenate(faces).astype(np.float32)
    normals = np.zeros_like(positions)
    for f in range(6):
        axis, side = divmod(f, 2)
        normals[4 * f : 4 * f + 4, axis] = 1.0 if side else -1.0
    triangles = np.concatenate([_QUAD + 4 * f for f in range(6)])
    return _mesh(key, positions, normals, triangles)


def plane_mesh(key, size=10.0) -> MeshData:
    h = size / 2
    positions = np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0]], np.float32)
    normals = np.tile(np.array([0, 0, 1], np.float32), (4, 1))
    return _mesh(key, positions, normals, _QUAD.copy())


def _mesh(key, positions, normals, triangles) -> MeshData:
    return MeshData(
        key=key,
        positions=positions,
        normals=normals,
        uvs=None,
        tangents=None,
        face_normals=None,
        triangles=triangles,
        material_ranges=[(0, 0, len(triangles))],
        bounds_min=positions.min(axis=0).astype(np.float64),
        bounds_max=positions.max(axis=0).astype(np.float64),
    )


def translation(x, y, z) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def point_light(position, power=100.0, shadow=True, name="Point") -> LightData:
    return LightData(
        kind="POINT",
        position=np.asarray(position, np.float64),
        axis=np.array([0.0, 0.0, -1.0]),
        intensity=np.full(3, power / (4 * math.pi)),
        casts_shadow=shadow,
        name=name,
    )


def sun_light(direction=(0.3, 0.2, -1.0), strength=2.0, shadow=True) -> LightData:
    axis = np.asarray(direction, np.float64)
    return LightData(
        kind="SUN",
        position=np.zeros(3),
        axis=axis / np.linalg.norm(axis),
        intensity=np.full(3, strength),
        casts_shadow=shadow,
        name="Sun",
    )


def camera(width=64, height=48, eye=(0.0, -8.0, 5.0), target=(0.0, 0.0, 0.5)) -> CameraData:
    eye = np.asarray(eye, np.float64)
    forward = np.asarray(target, np.float64) - eye
    return CameraData(
        view_matrix=look_at(eye, forward, (0, 0, 1)),
        projection_matrix=perspective(math.radians(50.0), 0.1, 100.0),
        width=width,
        height=height,
    )


def demo_snapshot(lights=(), material=None) -> SceneSnapshot:
    """A ground plane and two boxes standing on it, with `lights`."""
    material = material or MaterialData(key="Grey")
    snap = SceneSnapshot(lights=list(lights), materials={material.key: material})
    snap.meshes = {("plane",): plane_mesh(("plane",)), ("box",): box_mesh(("box",))}
    snap.instances = [
        InstanceData(("plane",), np.eye(4), (material.key,), name="Ground"),
        InstanceData(("box",), translation(-1.0, 0.0, 0.5), (material.key,), name="Box A"),
        InstanceData(("box",), translation(1.5, 1.0, 0.5), (material.key,), name="Box B"),
    ]
    return snap


def settings(**overrides) -> RenderSettings:
    return RenderSettings(**overrides)
