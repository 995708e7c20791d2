"""Shadow-volume geometry on the CPU (thesis 7.2.2; Heidmann 1991, Everitt & Kilgard 2002).

Pure NumPy, vectorised over edges and triangles. The GPU counting pass is volume_pass.py.

Pipeline for one caster and one light::

    verts, tris = weld(mesh.positions, mesh.triangles)            # object space, once per mesh
    world = transform_points(matrix_world, verts)                  # (and flip_winding if mirrored)
    edges = edge_adjacency(tris)                                   # once per mesh
    volume = silhouette_volume(world, tris, edges, light)          # per light and frame

Conventions
- Triangles wind counter-clockwise seen from the side their normal points to (Blender's).
- `light` is a LightData (kind, position, axis) or a homogeneous 4-vector: (x, y, z, 1) for a
  point light at that position, (dx, dy, dz, 0) for a directional light shining *along* d.
  POINT, SPOT and AREA lights are treated as points at `position`, SUN as directional `axis`.
- Face i is lit when dot(face normal, direction to the light) > 0.
- The volume is closed and wound outwards (front faces face out of the volume), so a ray
  that enters it crosses a front face: z-pass counts +1 front / -1 back in front of the scene
  depth, z-fail -1 front / +1 back behind it; a surface point is shadowed where the count > 0.
- Caps ("DARK" by default for closed meshes): the triangles facing away from the light,
  reversed, are the near cap and the same triangles pushed to infinity the far cap. Its
  z-fighting with the scene depth is then on surfaces that N.L already leaves unlit. Open
  meshes use "LIT" caps (light-facing triangles as near cap, pushed to infinity, reversed, as
  far cap); either way the side quads are the boundary of the cap set, so the volume is closed
  even for open meshes (a lone quad shadows only from its front side).
- Extrusion: by default to infinity, as homogeneous w = 0 vertices (v - L for a point light,
  the light's axis for a sun), which need a projection with an infinite far plane
  (volume_pass.infinite_far_projection) - and orthographic cameras cannot project
  w = 0 points at all. With `extrude_distance` the far vertices are finite (w = 1) points that
  distance beyond each vertex, for orthographic cameras; the volume must then end inside the
  camera's far plane for z-fail, and must reach past every receiver for either method.
"""

from typing import NamedTuple

import numpy as np

DEFAULT_WELD_TOLERANCE = 1.0e-5  # object units


class EdgeAdjacency(NamedTuple):
    """Every undirected edge of a triangle mesh once.

    vertices: (E, 2) int64, the edge as it runs in faces[:, 0]'s winding.
    faces: (E, 2) int64, the two adjacent triangles; faces[:, 1] is -1 on a boundary edge.
        A non-manifold edge (3+ faces) keeps its first two.
    face_counts: (E,) int64, how many triangles use the edge.
    closed: True when every edge has exactly two faces using it in opposite directions (a
        closed, consistently oriented 2-manifold: what z-fail needs).
    """

    vertices: np.ndarray
    faces: np.ndarray
    face_counts: np.ndarray
    closed: bool


class ShadowVolume(NamedTuple):
    """The volume of one caster for one light, ready for a GPUVertBuf and GPUIndexBuf.

    vertices: (M, 4) float32 homogeneous world positions (a 'VEC4' attribute).
    indices: (K, 3) uint32 triangles, wound outwards.
    light: (4,) float64 homogeneous light (position, 1) or (axis, 0).
    caster_vertices: (N, 3) float64 world vertices of the caster (for camera_inside_volume).
    silhouette: (S, 2) int64 caster vertex pairs of the silhouette edges, in the order the
        side quads run along them.
    infinite: True when the far vertices have w = 0.
    """

    vertices: np.ndarray
    indices: np.ndarray
    light: np.ndarray
    caster_vertices: np.ndarray
    silhouette: np.ndarray
    infinite: bool


# -- mesh preparation --------------------------------------------------------------------------


def weld(positions, triangles, tolerance: float = DEFAULT_WELD_TOLERANCE):
    """Merge corners that share a position (quantised to `tolerance`) into one vertex.

    positions: (C, 3) corner-expanded positions (MeshData.positions); triangles: (T, 3)
    corner indices. Returns (vertices (V, 3) float64, triangles (T', 3) int64 into them);
    triangles that collapse (two corners on one vertex) are dropped. Points closer than
    `tolerance` that round to different cells stay apart: pick it well above the noise.
    """
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    if len(positions) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    cells = np.ascontiguousarray(np.round(positions / float(tolerance)).astype(np.int64))
    # One 24-byte key per corner: 1-D np.unique is several times faster than axis=0.
    keys = cells.view(np.dtype((np.void, cells.dtype.itemsize * 3))).reshape(-1)
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    vertices = positions[first]
    tris = inverse.reshape(-1)[triangles]
    keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 2] != tris[:, 0])
    return vertices, tris[keep]


def transform_points(matrix, points) -> np.ndarray:
    """(N, 3) points through a (4, 4) affine matrix (float64)."""
    m = np.asarray(matrix, dtype=np.float64)
    p = np.asarray(points, dtype=np.float64)
    return p @ m[:3, :3].T + m[:3, 3]


def flip_winding(triangles) -> np.ndarray:
    """Reverse every triangle's winding (for a mirroring matrix_world, det < 0)."""
    return np.asarray(triangles)[:, ::-1].copy()


def edge_adjacency(tris) -> EdgeAdjacency:
    """Undirected edges with their (up to) two adjacent triangles; see EdgeAdjacency."""
    tris = np.asarray(tris, dtype=np.int64).reshape(-1, 3)
    t = len(tris)
    if t == 0:
        empty = np.zeros((0, 2), dtype=np.int64)
        return EdgeAdjacency(empty, empty.copy(), np.zeros(0, dtype=np.int64), False)
    start = tris.reshape(-1)  # half-edge k of triangle i runs tris[i, k] -> tris[i, (k+1) % 3]
    end = tris[:, [1, 2, 0]].reshape(-1)
    face = np.repeat(np.arange(t, dtype=np.int64), 3)
    n = int(tris.max()) + 1
    key = np.minimum(start, end) * n + np.maximum(start, end)
    order = np.argsort(key, kind="stable")
    key_sorted = key[order]
    is_first = np.ones(len(order), dtype=bool)
    is_first[1:] = key_sorted[1:] != key_sorted[:-1]
    first = np.flatnonzero(is_first)
    counts = np.diff(np.append(first, len(order)))
    h0 = order[first]
    has_second = counts >= 2
    h1 = np.where(has_second, order[np.minimum(first + 1, len(order) - 1)], -1)
    vertices = np.stack([start[h0], end[h0]], axis=1)
    faces = np.stack([face[h0], np.where(has_second, face[np.maximum(h1, 0)], -1)], axis=1)
    opposite = np.where(has_second, start[np.maximum(h1, 0)] == end[h0], False)
    closed = bool(np.all(counts == 2) and np.all(opposite))
    return EdgeAdjacency(vertices, faces, counts, closed)


def is_closed(edges_or_tris) -> bool:
    """True for a closed, consistently oriented mesh (an EdgeAdjacency or (T, 3) triangles)."""
    if isinstance(edges_or_tris, EdgeAdjacency):
        return edges_or_tris.closed
    return edge_adjacency(edges_or_tris).closed


# -- lights ------------------------------------------------------------------------------------


def homogeneous_light(light) -> np.ndarray:
    """(position, 1) for point-like lights, (axis, 0) for a sun; see the module conventions."""
    if hasattr(light, "kind"):
        if light.kind == "SUN":
            axis = np.asarray(light.axis, dtype=np.float64)
            return np.append(axis / np.linalg.norm(axis), 0.0)
        return np.append(np.asarray(light.position, dtype=np.float64), 1.0)
    h = np.asarray(light, dtype=np.float64).reshape(4)
    if h[3] == 0.0:
        return np.append(h[:3] / np.linalg.norm(h[:3]), 0.0)
    return np.append(h[:3] / h[3], 1.0)


def face_normals(vertices, tris) -> np.ndarray:
    """(T, 3) unnormalised face normals (cross product of the triangle's edges)."""
    v = np.asarray(vertices, dtype=np.float64)
    a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
    return np.cross(b - a, c - a)


def lit_faces(vertices, tris, light) -> np.ndarray:
    """(T,) bool: the triangle faces the light (dot(normal, direction to light) > 0)."""
    h = homogeneous_light(light)
    v = np.asarray(vertices, dtype=np.float64)
    normals = face_normals(v, tris)
    if h[3] == 0.0:
        to_light = np.broadcast_to(-h[:3], normals.shape)
    else:
        centre = (v[tris[:, 0]] + v[tris[:, 1]] + v[tris[:, 2]]) / 3.0
        to_light = h[:3] - centre
    return np.einsum("ij,ij->i", normals, to_light) > 0.0


def extrude(vertices, light, distance=None) -> np.ndarray:
    """(N, 4) far vertices: w = 0 directions away from the light, or finite points `distance`
    beyond each vertex along that direction."""
    h = homogeneous_light(light)
    v = np.asarray(vertices, dtype=np.float64)
    if h[3] == 0.0:
        direction = np.broadcast_to(h[:3], v.shape)
    else:
        direction = v - h[:3]
    if distance is None:
        return np.concatenate([direction, np.zeros((len(v), 1))], axis=1)
    length = np.linalg.norm(direction, axis=1, keepdims=True)
    unit = direction / np.where(length > 0.0, length, 1.0)
    return np.concatenate([v + float(distance) * unit, np.ones((len(v), 1))], axis=1)


# -- the volume --------------------------------------------------------------------------------


def silhouette_edges(tris, edges: EdgeAdjacency, in_cap) -> np.ndarray:
    """(S, 2) vertex pairs of the edges with exactly one adjacent face in the cap set, ordered
    as they run in that face's winding. With the lit set as caps these are the potential
    silhouette edges (a lit and an unlit face, or a lit face on a boundary)."""
    f0, f1 = edges.faces[:, 0], edges.faces[:, 1]
    cap0 = in_cap[f0]
    cap1 = np.where(f1 >= 0, in_cap[np.maximum(f1, 0)], False)
    sil = cap0 != cap1
    pairs = edges.vertices[sil]
    # edges.vertices run in f0's winding; where the cap face is f1, they run the other way.
    return np.where(cap0[sil, None], pairs, pairs[:, ::-1])


def silhouette_volume(
    vertices_world,
    tris,
    edges: EdgeAdjacency | None = None,
    light=None,
    *,
    caps: str = "AUTO",
    extrude_distance: float | None = None,
) -> ShadowVolume:
    """The closed, outward-wound shadow volume of a caster for `light` (module docstring).

    vertices_world: (N, 3) welded world-space vertices; tris: (T, 3) indices into them;
    edges: edge_adjacency(tris) (computed when None); light: LightData or homogeneous 4-vector.
    caps: "DARK" (unlit triangles as near cap), "LIT" (lit ones), "AUTO" (DARK when the mesh is
    closed, else LIT). extrude_distance: None for w = 0 vertices at infinity, else finite.

    Vertex layout: [0, N) the caster's vertices (w = 1), then its far vertices; a sun at
    infinity needs only one far vertex (every extrusion meets at the point (axis, 0)), so its
    far cap vanishes and the side quads become triangles.
    """
    if light is None:
        raise ValueError("silhouette_volume needs a light")
    v = np.asarray(vertices_world, dtype=np.float64).reshape(-1, 3)
    tris = np.asarray(tris, dtype=np.int64).reshape(-1, 3)
    if edges is None:
        edges = edge_adjacency(tris)
    h = homogeneous_light(light)
    if caps == "AUTO":
        caps = "DARK" if edges.closed else "LIT"
    if caps not in ("DARK", "LIT"):
        raise ValueError(f"caps must be 'AUTO', 'DARK' or 'LIT', got {caps!r}")
    lit = lit_faces(v, tris, h)
    in_cap = ~lit if caps == "DARK" else lit
    sil = silhouette_edges(tris, edges, in_cap)
    cap_tris = tris[in_cap]
    n = len(v)
    near = np.concatenate([v, np.ones((n, 1))], axis=1)
    # Dark caps lie behind the object seen from the light: reversed, they face into it (out of
    # the volume); lit caps keep their winding. Side quads along an edge a->b of the cap face:
    # (a, b, b', a') for dark caps, (b, a, a', b') for lit ones.
    if caps == "DARK":
        near_cap = cap_tris[:, ::-1]
        a, b = sil[:, 0], sil[:, 1]
    else:
        near_cap = cap_tris
        a, b = sil[:, 1], sil[:, 0]
    sun_apex = h[3] == 0.0 and extrude_distance is None
    if sun_apex:
        far = np.append(h[:3], 0.0)[None, :]
        apex = np.full(len(a), n, dtype=np.int64)
        sides = np.stack([a, b, apex], axis=1)
        parts = [near_cap, sides]
    else:
        far = extrude(v, h, extrude_distance)
        far_cap = cap_tris + n if caps == "DARK" else cap_tris[:, ::-1] + n
        quads_1 = np.stack([a, b, b + n], axis=1)
        quads_2 = np.stack([a, b + n, a + n], axis=1)
        parts = [near_cap, far_cap, quads_1, quads_2]
    indices = np.concatenate(parts, axis=0) if parts else np.zeros((0, 3), dtype=np.int64)
    vertices = np.concatenate([near, far], axis=0).astype(np.float32)
    return ShadowVolume(
        vertices=vertices,
        indices=indices.astype(np.uint32).reshape(-1, 3),
        light=h,
        caster_vertices=v,
        silhouette=np.stack([a, b], axis=1),
        infinite=extrude_distance is None,
    )


def signed_volume(vertices, tris) -> float:
    """Signed volume of a closed mesh of finite vertices (positive when wound outwards)."""
    p = np.asarray(vertices, dtype=np.float64)
    if p.shape[1] == 4:
        p = p[:, :3] / p[:, 3:4]
    tris = np.asarray(tris, dtype=np.int64)
    return float(
        np.einsum("ij,ij->i", p[tris[:, 0]], np.cross(p[tris[:, 1]], p[tris[:, 2]])).sum() / 6.0
    )


# -- z-pass or z-fail --------------------------------------------------------------------------


def near_plane_corners(view_projection) -> np.ndarray:
    """(4, 3) world corners of the near clip rectangle (NDC z = -1), counter-clockwise."""
    inv = np.linalg.inv(np.asarray(view_projection, dtype=np.float64))
    ndc = np.array([[-1, -1, -1, 1], [1, -1, -1, 1], [1, 1, -1, 1], [-1, 1, -1, 1]], float)
    p = ndc @ inv.T
    return p[:, :3] / p[:, 3:4]


def camera_inside_volume(view_projection, volume_or_light, caster_vertices=None, margin=1e-6):
    """Conservative: False only when the near clip rectangle surely misses the shadow volume.

    A point on the near rectangle is in shadow when its segment to the light hits the caster,
    so the volume meets the rectangle only if the caster meets the union of those segments:
    the pyramid from the light to the rectangle (a prism towards a sun). That polytope is
    convex; the caster surely misses it when all its vertices lie outside one of its planes.
    When this returns False z-pass is exact; when True, use z-fail (closed casters).

    volume_or_light: a ShadowVolume, or a light with `caster_vertices` given.
    """
    if isinstance(volume_or_light, ShadowVolume):
        h = volume_or_light.light
        caster = volume_or_light.caster_vertices
    else:
        h = homogeneous_light(volume_or_light)
        caster = np.asarray(caster_vertices, dtype=np.float64).reshape(-1, 3)
    if len(caster) == 0:
        return False
    corners = near_plane_corners(view_projection)
    scale = max(float(np.abs(corners).max()), float(np.abs(caster).max()), 1.0)
    eps = margin * scale
    centre = corners.mean(axis=0)
    normals, points = [], []
    rect_normal = np.cross(corners[1] - corners[0], corners[2] - corners[0])
    if h[3] == 0.0:
        toward = -h[:3]  # from the rectangle to the sun
        interior = centre + toward * scale
        for i in range(4):  # four planes: a fixed-size loop, not over mesh elements
            normals.append(np.cross(corners[(i + 1) % 4] - corners[i], toward))
            points.append(corners[i])
    else:
        interior = (corners.sum(axis=0) + h[:3]) / 5.0
        for i in range(4):
            normals.append(np.cross(corners[i] - h[:3], corners[(i + 1) % 4] - h[:3]))
            points.append(h[:3])
    normals.append(rect_normal)
    points.append(centre)
    if h[3] != 0.0:  # the pyramid lies between the light's plane and the rectangle's
        normals.append(rect_normal)
        points.append(h[:3])
    normals = np.array(normals)
    points = np.array(points)
    lengths = np.linalg.norm(normals, axis=1)
    if np.any(lengths < 1e-12 * scale * scale):
        return True  # degenerate polytope (light in the near plane's plane): assume inside
    normals /= lengths[:, None]
    # Orient every plane outwards, away from an interior point.
    side = np.einsum("ij,ij->i", normals, interior - points)
    if np.any(np.abs(side) < eps):
        return True
    normals[side > 0] *= -1.0
    distances = np.einsum("pj,pvj->pv", normals, caster[None, :, :] - points[:, None, :])
    separated = np.all(distances > eps, axis=1)
    return not bool(np.any(separated))


def points_in_shadow(points, light, vertices, tris) -> np.ndarray:
    """(P,) bool: the segment from each point to the light (a ray towards a sun) hits a
    triangle (Moller-Trumbore, vectorised over points x triangles). For tests and checks."""
    h = homogeneous_light(light)
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    v = np.asarray(vertices, dtype=np.float64)
    tris = np.asarray(tris, dtype=np.int64)
    a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
    e1, e2 = b - a, c - a
    if h[3] == 0.0:
        d = np.broadcast_to(-h[:3], p.shape)
        t_max = np.inf
    else:
        d = h[:3] - p
        t_max = 1.0
    pv = np.cross(d[:, None, :], e2[None, :, :])
    det = np.einsum("tj,ptj->pt", e1, pv)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = p[:, None, :] - a[None, :, :]
    u = np.einsum("ptj,ptj->pt", s, pv) * inv
    q = np.cross(s, e1[None, :, :])
    w = np.einsum("pj,ptj->pt", d, q) * inv
    t = np.einsum("tj,ptj->pt", e2, q) * inv
    hit = ok & (u >= 0) & (w >= 0) & (u + w <= 1) & (t > 1e-9) & (t < t_max)
    return hit.any(axis=1)
