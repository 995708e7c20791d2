"""Shadow volumes: the NumPy geometry (weld, adjacency, silhouettes, winding) and the GPU count
(z-pass, z-fail, AUTO) against the analytic shadow of a cube on a plane."""

import math

import numpy as np
import pytest

from devkit.gpu_probe import run_on_gpu
from devkit.polygons import convex_hull, inside_and_distance
from lucent.core.scene_data import LightData
from lucent.core.shadows import map_plan as shadow_layout
from lucent.core.shadows import volume_geometry as sv

# -- meshes -------------------------------------------------------------------------------------


def box(lo=(0.0, 0.0, 0.0), hi=(1.0, 1.0, 1.0)):
    """8 vertices, 12 outward counter-clockwise triangles."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    corners = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], float)
    vertices = lo + corners * (hi - lo)
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    tris = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
    return vertices, np.array(tris, dtype=np.int64)


def uv_sphere(rings=12, segments=24, radius=1.0):
    theta = np.linspace(0.0, math.pi, rings + 1)[1:-1]
    phi = np.linspace(0.0, 2.0 * math.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    vertices = radius * np.concatenate([[[0, 0, 1]], ring, [[0, 0, -1]]])
    bottom = len(vertices) - 1
    tris = []
    for j in range(segments):
        k = (j + 1) % segments
        tris.append((0, 1 + j, 1 + k))
        base = 1 + (rings - 2) * segments
        tris.append((bottom, base + k, base + j))
        for i in range(rings - 2):
            a, b = 1 + i * segments + j, 1 + i * segments + k
            c, d = a + segments, b + segments
            tris += [(a, c, d), (a, d, b)]
    return vertices, np.array(tris, dtype=np.int64)


def corner_expand(vertices, tris):
    """What MeshData holds: one position per corner, triangles as uint32 corner indices."""
    positions = np.asarray(vertices, np.float32)[np.asarray(tris).reshape(-1)]
    return positions, np.arange(len(positions), dtype=np.uint32).reshape(-1, 3)


def welded(vertices, tris):
    return sv.weld(*corner_expand(vertices, tris))


# -- NumPy tests --------------------------------------------------------------------------------


def test_weld_merges_corners_and_drops_degenerate_triangles():
    vertices, tris = box()
    positions, corners = corner_expand(vertices, tris)
    positions = positions + np.random.default_rng(1).normal(0, 1e-7, positions.shape)
    out_vertices, out_tris = sv.weld(positions, corners, tolerance=1e-4)
    assert len(positions) == 36 and len(out_vertices) == 8 and len(out_tris) == 12
    np.testing.assert_allclose(out_vertices[out_tris], vertices[tris], atol=1e-6)
    # A sliver whose corners weld onto one edge collapses and is dropped.
    sliver = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 1e-7]], np.float32)
    v2, t2 = sv.weld(np.concatenate([positions, sliver]), np.vstack([corners, [[36, 37, 38]]]))
    assert len(t2) == 12


def test_edge_adjacency_closed_cube_and_sphere():
    for mesh in (box(), uv_sphere()):
        vertices, tris = welded(*mesh)
        edges = sv.edge_adjacency(tris)
        assert edges.closed and sv.is_closed(edges) and sv.is_closed(tris)
        assert len(edges.vertices) == 3 * len(tris) // 2
        assert len(vertices) - len(edges.vertices) + len(tris) == 2  # Euler: a sphere
        assert np.all(edges.faces >= 0) and np.all(edges.face_counts == 2)
        # vertices run in faces[:, 0]'s winding, the reverse in faces[:, 1]'s.
        for column, (a, b) in ((0, (0, 1)), (1, (1, 0))):
            f = tris[edges.faces[:, column]]
            runs = [
                (f[:, k] == edges.vertices[:, a]) & (f[:, (k + 1) % 3] == edges.vertices[:, b])
                for k in range(3)
            ]
            assert np.all(np.any(runs, axis=0))


def test_edge_adjacency_open_and_misoriented_meshes():
    vertices, tris = box()
    open_box = tris[:-2]  # one side missing
    edges = sv.edge_adjacency(open_box)
    assert not edges.closed
    boundary = edges.faces[:, 1] < 0
    assert boundary.sum() == 4 and np.all(edges.face_counts[boundary] == 1)
    flipped = tris.copy()
    flipped[0] = flipped[0, ::-1]  # every edge has two faces, but one runs the same way
    assert np.all(sv.edge_adjacency(flipped).face_counts == 2)
    assert not sv.is_closed(flipped)
    quad = np.array([[0, 1, 2], [0, 2, 3]])
    assert not sv.is_closed(quad) and len(sv.edge_adjacency(quad).vertices) == 5


def test_cube_lit_from_a_corner_has_six_silhouette_edges():
    vertices, tris = welded(*box())
    edges = sv.edge_adjacency(tris)
    for light in ([3.0, 4.0, 5.0, 1.0], [-1.0, -2.0, -3.0, 0.0]):
        for caps in ("DARK", "LIT"):
            volume = sv.silhouette_volume(vertices, tris, edges, light, caps=caps)
            assert len(volume.silhouette) == 6
            # The silhouette is one closed loop: every vertex has in- and out-degree 1.
            assert sorted(volume.silhouette[:, 0]) == sorted(volume.silhouette[:, 1])
            assert len(set(volume.silhouette[:, 0])) == 6
    # Face-on: only the 4 edges around the lit face.
    face_on = sv.silhouette_volume(vertices, tris, edges, [0.5, 0.5, 5.0, 1.0])
    assert len(face_on.silhouette) == 4


def _loops(pairs):
    """Number of cycles of a directed edge set where every vertex has in/out degree 1."""
    nxt = dict(zip(pairs[:, 0].tolist(), pairs[:, 1].tolist(), strict=True))
    seen, loops = set(), 0
    for start in nxt:
        if start in seen:
            continue
        loops += 1
        v = start
        while v not in seen:
            seen.add(v)
            v = nxt[v]
    return loops


def test_sphere_silhouette_is_one_closed_loop():
    vertices, tris = welded(*uv_sphere(16, 32))
    edges = sv.edge_adjacency(tris)
    for light in ([3.1, 1.7, 2.3, 1.0], [0.3, -0.2, 0.9, 0.0], [0.1, 0.2, 4.0, 1.0]):
        volume = sv.silhouette_volume(vertices, tris, edges, light)
        pairs = volume.silhouette
        assert len(pairs) >= 16
        assert len(set(pairs[:, 0].tolist())) == len(pairs)  # out-degree 1
        assert sorted(pairs[:, 0].tolist()) == sorted(pairs[:, 1].tolist())  # in == out
        assert _loops(pairs) == 1


@pytest.mark.parametrize("caps", ["DARK", "LIT"])
@pytest.mark.parametrize("light", [[3.0, 4.0, 5.0, 1.0], [1.0, 2.0, -3.0, 0.0], [0.4, 0.6, 9, 1]])
def test_volume_is_closed_and_wound_outwards(caps, light):
    for mesh in (box(), uv_sphere()):
        vertices, tris = welded(*mesh)
        edges = sv.edge_adjacency(tris)
        finite = sv.silhouette_volume(vertices, tris, edges, light, caps=caps, extrude_distance=20)
        assert sv.is_closed(finite.indices)
        assert finite.vertices.dtype == np.float32 and finite.vertices.shape[1] == 4
        assert finite.indices.dtype == np.uint32
        assert sv.signed_volume(finite.vertices, finite.indices) > 1.0  # outwards
        infinite = sv.silhouette_volume(vertices, tris, edges, light, caps=caps)
        assert sv.is_closed(infinite.indices)
        far = infinite.vertices[len(vertices) :]
        assert np.all(infinite.vertices[: len(vertices), 3] == 1.0) and np.all(far[:, 3] == 0.0)
        if light[3] == 0.0:
            assert len(far) == 1  # a sun's extrusions meet in one point at infinity


def test_open_mesh_volume_uses_lit_caps_and_is_closed():
    quad_vertices = np.array([[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    quad = np.array([[0, 1, 2], [0, 2, 3]])
    edges = sv.edge_adjacency(quad)
    volume = sv.silhouette_volume(quad_vertices, quad, edges, [0.5, 0.5, 3, 1], extrude_distance=5)
    assert len(volume.silhouette) == 4 and sv.is_closed(volume.indices)
    assert sv.signed_volume(volume.vertices, volume.indices) > 0
    # From below the quad faces away from the light: one-sided, it casts nothing.
    below = sv.silhouette_volume(quad_vertices, quad, edges, [0.5, 0.5, -3, 1])
    assert len(below.indices) == 0


def test_light_data_kinds():
    vertices, tris = welded(*box())
    point = LightData("POINT", np.array([3.0, 4, 5]), np.array([0, 0, -1.0]), np.ones(3))
    sun = LightData("SUN", np.array([3.0, 4, 5]), np.array([0, 0, -2.0]), np.ones(3))
    np.testing.assert_allclose(sv.homogeneous_light(point), [3, 4, 5, 1])
    np.testing.assert_allclose(sv.homogeneous_light(sun), [0, 0, -1, 0])
    assert sv.lit_faces(vertices, tris, sun).sum() == 2  # the top
    assert len(sv.silhouette_volume(vertices, tris, None, sun).silhouette) == 4


# -- cameras and the analytic shadow -------------------------------------------------------------

CUBE = ((-0.5, -0.5, 1.0), (0.5, 0.5, 2.0))
LIGHT = np.array([1.5, 1.0, 5.0, 1.0])
SIZE = 64


def look_down(eye):
    view = np.eye(4)
    view[:3, 3] = -np.asarray(eye, float)  # a camera looking along -z with +y up
    return view


def orthographic(half, near, far):
    return shadow_layout.orthographic(-half, half, -half, half, near, far)


def perspective(fov_deg, near, far):
    return shadow_layout.perspective(math.radians(fov_deg), near, far)


def to_pixels(view_projection, points):
    h = np.concatenate([points, np.ones((len(points), 1))], 1) @ np.asarray(view_projection).T
    ndc = h[:, :2] / h[:, 3:4]
    return (ndc + 1.0) * 0.5 * SIZE


def expected_shadow(view_projection, camera_sees_cube, light=LIGHT):
    """(SIZE, SIZE) expected shadow mask (rows bottom-up) and a mask of pixels to judge.

    The cube's shadow on z = 0 is the convex hull of its vertices projected from the light
    (along a sun's direction);
    projected to the screen it stays a convex polygon. Where the camera sees the cube it sees
    its lit top (expected: not shadowed). Pixels within 1 px of either outline are not judged.
    """
    cube_vertices, _ = box(*CUBE)
    if light[3] == 0.0:
        d = np.asarray(light[:3], float)
        on_plane = cube_vertices - d * (cube_vertices[:, 2] / d[2])[:, None]
    else:
        p = np.asarray(light[:3], float)
        scale = p[2] / (p[2] - cube_vertices[:, 2])
        on_plane = p + (cube_vertices - p) * scale[:, None]
    shadow_px = convex_hull(to_pixels(view_projection, on_plane))
    ys, xs = np.mgrid[0:SIZE, 0:SIZE]
    centres = np.stack([xs.ravel() + 0.5, ys.ravel() + 0.5], 1)
    in_shadow, d_shadow = inside_and_distance(shadow_px, centres)
    judged = d_shadow > 1.0
    if camera_sees_cube:
        cube_px = convex_hull(to_pixels(view_projection, cube_vertices))
        on_cube, d_cube = inside_and_distance(cube_px, centres)
        in_shadow &= ~on_cube
        judged &= d_cube > 1.0
    return in_shadow.reshape(SIZE, SIZE), judged.reshape(SIZE, SIZE)


# -- GPU tests ----------------------------------------------------------------------------------

SUN = np.array([-0.8, -0.5, -1.0, 0.0])  # shining along this direction
SCENARIOS = {
    # name: (projection, eye, camera sees the cube, extrude_distance, camera inside the volume,
    #        light)
    "ortho_outside": (orthographic(3.0, 0.1, 50.0), (0, 0, 10), True, 30.0, False, LIGHT),
    "persp_outside": (perspective(40.0, 0.1, 100.0), (0, 0, 12), True, None, False, LIGHT),
    "ortho_inside": (orthographic(1.2, 0.01, 50.0), (-0.3, -0.2, 0.5), False, 30.0, True, LIGHT),
    "persp_inside": (perspective(120.0, 0.01, 100.0), (-0.3, -0.2, 0.5), False, None, True, LIGHT),
    "sun_outside": (perspective(40.0, 0.1, 100.0), (0, 0, 12), True, None, False, SUN),
    "sun_inside": (perspective(120.0, 0.01, 100.0), (-0.6, -0.4, 0.5), False, None, True, SUN),
}


def _render_all():
    from lucent.core.gpu.shader_cache import ShaderCache
    from lucent.core.shadows import volume_pass as svp

    shaders = ShaderCache()
    cube_vertices, cube_tris = welded(*box(*CUBE))
    edges = sv.edge_adjacency(cube_tris)
    plane = (np.array([[-20, -20, 0], [20, -20, 0], [20, 20, 0], [-20, 20, 0]], float),)
    plane = (plane[0], np.array([[0, 1, 2], [0, 2, 3]]))
    results = {}
    for name, (projection, eye, _, distance, _, light) in SCENARIOS.items():
        is_ortho = projection[3, 3] == 1.0
        view_projection = svp.volume_projection(projection, is_ortho) @ look_down(eye)
        volume = sv.silhouette_volume(
            cube_vertices, cube_tris, edges, light, extrude_distance=distance
        )
        depth = svp.render_scene_depth(
            (SIZE, SIZE), view_projection, [plane, (cube_vertices, cube_tris)], shaders=shaders
        )
        counts = {}
        for method in ("ZPASS", "ZFAIL", "AUTO"):
            texture = svp.count_shadow_volume(
                depth, view_projection, [volume], method, shaders=shaders
            )
            counts[method] = svp.read_count(texture)
        counts["chosen"] = svp.choose_method(view_projection, volume)
        # Two casters (here the same one twice) add up in one target, whatever the method.
        texture = svp.count_shadow_volume(depth, view_projection, [volume, volume], "ZFAIL")
        counts["twice"] = svp.read_count(texture)
        results[name] = counts
    return results


@pytest.fixture(scope="module")
def gpu_counts():
    from devkit.builders import empty_scene

    empty_scene(8, 8)
    return run_on_gpu(_render_all)


def _mismatches(name, shadowed):
    projection, eye, sees_cube, _, _, light = SCENARIOS[name]
    view_projection = projection @ look_down(eye)
    expected, judged = expected_shadow(view_projection, sees_cube, light)
    assert expected[judged].sum() > 40 and (~expected[judged]).sum() > 40  # both occur
    return int(((shadowed != expected) & judged).sum())


@pytest.mark.parametrize("name", ["ortho_outside", "persp_outside", "sun_outside"])
def test_count_matches_analytic_shadow_camera_outside(gpu_counts, name):
    counts = gpu_counts[name]
    assert counts["chosen"] == "ZPASS"
    for method in ("ZPASS", "ZFAIL", "AUTO"):
        c = counts[method]
        np.testing.assert_array_equal(c, np.round(c))  # whole numbers
        assert c.min() >= 0.0 and c.max() <= 1.0  # one convex caster
        assert _mismatches(name, c > 0.5) == 0, method
    # z-pass and z-fail agree outside the volume, to the pixel.
    assert np.count_nonzero((counts["ZPASS"] > 0.5) != (counts["ZFAIL"] > 0.5)) == 0
    np.testing.assert_array_equal(counts["twice"], 2.0 * counts["ZFAIL"])


@pytest.mark.parametrize("name", ["ortho_inside", "persp_inside", "sun_inside"])
def test_camera_inside_volume_needs_zfail(gpu_counts, name):
    counts = gpu_counts[name]
    assert counts["chosen"] == "ZFAIL"
    assert _mismatches(name, counts["ZFAIL"] > 0.5) == 0
    assert _mismatches(name, counts["AUTO"] > 0.5) == 0
    np.testing.assert_array_equal(counts["AUTO"], counts["ZFAIL"])
    assert _mismatches(name, counts["ZPASS"] > 0.5) > 100  # z-pass misses the near-plane entry


def test_camera_inside_volume_cpu():
    from lucent.core.shadows.volume_pass import infinite_far_projection

    vertices, tris = welded(*box(*CUBE))
    for name, (projection, eye, _, _, inside, light) in SCENARIOS.items():
        volume = sv.silhouette_volume(vertices, tris, None, light)
        vp = projection @ look_down(eye)
        assert sv.camera_inside_volume(vp, volume) == inside, name
        if projection[3, 3] == 0.0:
            vp_inf = infinite_far_projection(projection) @ look_down(eye)
            assert sv.camera_inside_volume(vp_inf, volume) == inside, name
        # The exact point test agrees at the camera position.
        assert sv.points_in_shadow([eye], light, vertices, tris)[0] == inside, name
    # A sun straight above: the camera at (0, 0, 0.5) under the cube is inside, at (3, 0, 0.5) not.
    sun = [0.0, 0.0, -1.0, 0.0]
    sun_volume = sv.silhouette_volume(vertices, tris, None, sun)
    projection = perspective(60.0, 0.05, 100.0)
    assert sv.camera_inside_volume(projection @ look_down((0, 0, 0.5)), sun_volume)
    assert not sv.camera_inside_volume(projection @ look_down((3, 0, 0.5)), sun_volume)
