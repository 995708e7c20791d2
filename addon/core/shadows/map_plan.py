"""Which shadow-map layers a frame needs and the light-space matrices of each (pure NumPy).

Every light that casts shadows gets layers in one R32F array texture (the shadow atlas):
a spot one perspective layer covering its cone, a point light up to six 90-degree cube faces
(a face that sees no caster is skipped and reads as lit), a sun one orthographic layer fitted
to what the camera sees and to the casters that can shade it. A light whose layers would see
no caster, or whose coverage misses every visible receiver, gets none: no shadow pass.
The maps store linear distance (spot, point: to the light; sun: along its axis), so the bias
can be stated in texels at the receiver's distance and needs no per-scene tuning.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..culling import visible_mask
from ..graph.frame_graph import PassNode, TargetSpec
from ..limits import MAX_CASCADES, MAX_SHADOW_MAPS, MAX_SHADOW_PAGES, MAX_SHADOW_TILES
from .atlas_tiles import SHADOW_TILE_MIN, pack_tiles, texels_needed
from .cube_faces import CUBE_FACES

SHADOW_ATLAS = "shadow_atlas"  # kept by the shadow-map pass between frames


@dataclass
class ShadowLayer:
    light_index: int
    view_projection: np.ndarray  # world -> light clip space
    origin: np.ndarray  # light position (perspective) or the ortho frame's origin
    axis: np.ndarray  # the direction distances are measured along (ortho) / face forward
    perspective: bool
    texel_scale: float  # world size of one texel at distance 1 (perspective) or everywhere
    casters: tuple = ()  # instance indices drawn into this layer
    # (page, x, y, size) of its tile in the atlas (size 0: no map, reads lit), set once
    # every layer is planned (_place_tiles; the sky maps: a page each).
    tile: tuple = None
    cube_face: int = -1  # a point light's face (its map is the cube's, shadows.glsl)


@dataclass
class ShadowLayout:
    size: int
    layers: list = field(default_factory=list)  # [ShadowLayer] in atlas order
    first_layer: dict = field(default_factory=dict)  # light index -> first layer
    layer_count: dict = field(default_factory=dict)  # light index -> layers (6 for a point)
    # The projections the shaders read (ShadowBlock map_*): a layer for each spot, area light
    # and cascade, a cube's first face for its six; light index -> its first.
    maps: list = field(default_factory=list)
    first_map: dict = field(default_factory=dict)
    skipped_faces: dict = field(default_factory=dict)  # light index -> [cube faces skipped]
    dropped: list = field(default_factory=list)  # lights past the block's maps: no shadows
    cascade_far: dict = field(default_factory=dict)  # sun light index -> far depth per cascade
    pages: int = 0  # atlas layers the tiles fill
    page_size: int = 0  # their texels a side: the largest tile's (at most `size`)
    reduced: bool = False  # tiles halved to fit MAX_SHADOW_PAGES (a warning)


def look_at(eye, forward, up) -> np.ndarray:
    f = np.asarray(forward, dtype=np.float64)
    f = f / np.linalg.norm(f)
    up = np.asarray(up, dtype=np.float64)
    if abs(np.dot(f, up)) > 0.999:
        up = np.array([1.0, 0.0, 0.0]) if abs(f[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = s, u, -f
    view[:3, 3] = -view[:3, :3] @ np.asarray(eye, dtype=np.float64)
    return view


def perspective(fov, near, far) -> np.ndarray:
    t = 1.0 / math.tan(0.5 * fov)
    p = np.zeros((4, 4))
    p[0, 0] = p[1, 1] = t
    p[2, 2] = -(far + near) / (far - near)
    p[2, 3] = -2.0 * far * near / (far - near)
    p[3, 2] = -1.0
    return p


def orthographic(left, right, bottom, top, near, far) -> np.ndarray:
    p = np.eye(4)
    p[0, 0], p[1, 1], p[2, 2] = 2 / (right - left), 2 / (top - bottom), -2 / (far - near)
    p[0, 3] = -(right + left) / (right - left)
    p[1, 3] = -(top + bottom) / (top - bottom)
    p[2, 3] = -(far + near) / (far - near)
    return p


def _corners(lo, hi):
    bits = np.array([[(i >> k) & 1 for k in range(3)] for i in range(8)], dtype=np.float64)
    return lo[:, None, :] + (hi - lo)[:, None, :] * bits[None]


def world_boxes(snapshot, indices):
    """(n, 8, 3) world-space corners of the instances' boxes."""
    if not len(indices):
        return np.zeros((0, 8, 3))
    lo = np.array([snapshot.meshes[snapshot.instances[i].mesh_key].bounds_min for i in indices])
    hi = np.array([snapshot.meshes[snapshot.instances[i].mesh_key].bounds_max for i in indices])
    local = _corners(lo, hi)
    m = np.array([snapshot.instances[i].matrix_world for i in indices])
    return np.einsum("nij,nkj->nki", m[:, :3, :3], local) + m[:, None, :3, 3]


def _sees_any(view_projection, boxes):
    if not len(boxes):
        return np.zeros(0, dtype=bool)
    lo, hi = boxes.min(axis=1), boxes.max(axis=1)
    eye = np.broadcast_to(np.eye(4), (len(boxes), 4, 4))
    return visible_mask(lo, hi, eye, view_projection)


def _distance_range(origin, boxes):
    corners = boxes.reshape(-1, 3)
    far = float(np.linalg.norm(corners - origin, axis=1).max()) * 1.01 + 1e-3
    return max(far * 1e-4, 1e-4), far


def plan_shadows(
    snapshot,
    camera_view_projection,
    visible,
    size,
    casters_for=None,
    camera_view=None,
    screen_camera=None,
) -> ShadowLayout:
    """`visible`: indices of instances the camera sees (the receivers). `casters_for`: light
    index -> the instance indices it maps (only those lights get maps); default every light
    with every caster. `screen_camera` (a CameraData): fit each perspective map's texels to
    the pixels of its receivers (Resolution: By Screen Size); None: every map `size`."""
    layout = ShadowLayout(size=size)
    all_casters = [i for i, inst in enumerate(snapshot.instances) if inst.casts_shadow]
    receiver_boxes = world_boxes(snapshot, list(visible))
    if not all_casters or not len(receiver_boxes):
        return layout
    for index, light in enumerate(snapshot.lights):
        if not light.casts_shadow:
            continue
        casters = all_casters if casters_for is None else casters_for.get(index, [])
        caster_boxes = world_boxes(snapshot, casters)
        if not len(caster_boxes):
            continue
        # The light's empty faces and cascades, kept only if the light gets its maps.
        skipped, cascades = {}, {}
        if light.kind == "SUN":
            layers = _sun_layers(
                index,
                light,
                camera_view_projection,
                caster_boxes,
                receiver_boxes,
                size,
                camera_view,
                cascades,
            )
        elif light.kind == "POINT" or (light.kind == "SPOT" and light.spot_cos_half < 0.2):
            layers = _cube_layers(index, light, caster_boxes, receiver_boxes, size, skipped)
        else:  # spot, and area lights approximated as a spot of 160 degrees along their axis
            layers = _spot_layers(index, light, caster_boxes, receiver_boxes, size)
        if not layers:
            continue
        maps = layers[:1] if layers[0].cube_face >= 0 else layers
        if (
            len(layout.layers) + len(layers) > MAX_SHADOW_TILES
            or len(layout.maps) + len(maps) > MAX_SHADOW_MAPS
        ):
            layout.dropped.append(light.name or f"light {index}")
            continue
        layout.skipped_faces.update(skipped)
        layout.cascade_far.update(cascades)
        if index in cascades:
            layout.skipped_faces[index] = cascades[index][1]
        for layer in layers:
            layer.casters = tuple(casters)
        layout.first_map[index] = len(layout.maps)
        layout.maps.extend(maps)
        layout.first_layer[index] = len(layout.layers)
        layout.layer_count[index] = len(layers)
        layout.layers.extend(layers)
    _place_tiles(layout, receiver_boxes, camera_view_projection, screen_camera)
    return layout


def _place_tiles(layout, receiver_boxes, camera_view_projection, screen_camera):
    """Each layer's tile: no texels for an empty face or cascade, else `size` or (screen
    fit) what its receivers' pixels need, packed into the atlas's pages."""
    size = layout.size
    frustum = np.concatenate(_frustum_edges(camera_view_projection))
    sizes = []
    for k, layer in enumerate(layout.layers):
        face = k - layout.first_layer[layer.light_index]
        if face in layout.skipped_faces.get(layer.light_index, ()):
            sizes.append(0)
        elif screen_camera is None or not layer.perspective:
            sizes.append(size)  # a sun's cascades already fit the view
        else:
            seen = receiver_boxes[_sees_any(layer.view_projection, receiver_boxes)]
            points = np.zeros((0, 3))
            if len(seen):
                corners = seen.reshape(-1, 3)
                points = _frustum_in_box(frustum, corners.min(axis=0), corners.max(axis=0))
            sizes.append(
                texels_needed(layer.origin, layer.texel_scale, size, points, screen_camera)
            )
    # Pages as wide as the largest tile (a frame of small tiles allocates no Map Size pages),
    # widened before any tile is halved to fit.
    page = max(max(sizes, default=0), SHADOW_TILE_MIN)
    area = sum(s * s for s in sizes)
    while page < size and area > MAX_SHADOW_PAGES * page * page:
        page *= 2
    layout.page_size = page
    tiles, layout.pages, layout.reduced = pack_tiles(sizes, page, MAX_SHADOW_PAGES)
    for layer, tile in zip(layout.layers, tiles, strict=True):
        layer.tile = tile
        if tile[3] > 0:
            layer.texel_scale *= size / tile[3]


def _spot_layers(index, light, caster_boxes, receiver_boxes, size):
    if light.kind == "SPOT":
        fov = 2.0 * math.acos(max(min(light.spot_cos_half, 1.0), 0.2)) + math.radians(2.0)
    else:
        fov = math.radians(160.0)  # an area light lights its front hemisphere
    near, far = _distance_range(light.position, np.concatenate([caster_boxes, receiver_boxes]))
    vp = perspective(fov, near, far) @ look_at(light.position, light.axis, (0, 0, 1))
    if not _sees_any(vp, caster_boxes).any() or not _sees_any(vp, receiver_boxes).any():
        return []
    return [
        ShadowLayer(
            index,
            vp,
            light.position.copy(),
            light.axis.copy(),
            True,
            2.0 * math.tan(0.5 * fov) / size,
        )
    ]


def _cube_layers(index, light, caster_boxes, receiver_boxes, size, skipped_out):
    near, far = _distance_range(light.position, np.concatenate([caster_boxes, receiver_boxes]))
    projection = perspective(math.pi / 2, near, far)
    layers, skipped, any_face = [], [], False
    for face, (forward, up) in enumerate(CUBE_FACES):
        vp = projection @ look_at(light.position, forward, up)
        sees = _sees_any(vp, caster_boxes).any() and _sees_any(vp, receiver_boxes).any()
        any_face |= bool(sees)
        if not sees:
            skipped.append(face)
        layers.append(
            ShadowLayer(
                index,
                vp,
                light.position.copy(),
                np.array(forward, float),
                True,
                2.0 / size,
                cube_face=face,
            )
        )
    if not any_face:
        return []
    skipped_out[index] = skipped
    return layers


# Sun cascades (Engel 2006; splits after Zhang et al. 2006, "practical" scheme): when the
# visible receivers span more than CASCADE_RATIO in view depth, the view is cut into up to
# MAX_CASCADES slices, each with its own fitted map, so texels near the eye stay small.
CASCADE_RATIO = 4.0
CASCADE_LAMBDA = 0.75  # blend of logarithmic (1) and uniform (0) splits


def cascade_splits(near, far, count, blend=CASCADE_LAMBDA) -> np.ndarray:
    """count + 1 view depths from near to far."""
    i = np.arange(count + 1) / count
    return blend * near * (far / near) ** i + (1.0 - blend) * (near + (far - near) * i)


def _frustum_edges(camera_view_projection):
    """The camera frustum's 4 edges as (near corners, far corners), world space."""
    inv = np.linalg.inv(camera_view_projection)
    corners = []
    for z in (-1.0, 1.0):
        ndc = np.array([[x, y, z, 1.0] for x in (-1, 1) for y in (-1, 1)])
        world = ndc @ inv.T
        corners.append(world[:, :3] / world[:, 3:4])
    return corners[0], corners[1]


def _sun_layers(
    index,
    light,
    camera_view_projection,
    caster_boxes,
    receiver_boxes,
    size,
    camera_view=None,
    cascades_out=None,
):
    near_c, far_c = _frustum_edges(camera_view_projection)
    if camera_view is None:
        return _sun_layer(
            index, light, np.concatenate([near_c, far_c]), caster_boxes, receiver_boxes, size
        )
    view = np.asarray(camera_view, dtype=np.float64)
    depth_of = lambda p: -(p @ view[:3, :3].T + view[:3, 3])[:, 2]  # noqa: E731
    d_near, d_far = float(depth_of(near_c).mean()), float(depth_of(far_c).mean())
    rec_depth = depth_of(receiver_boxes.reshape(-1, 3))
    lo = max(d_near, float(rec_depth.min()), 1e-4)
    hi = min(d_far, float(rec_depth.max()))
    edges = far_c - near_c
    perspective = not np.allclose(edges, edges[0], rtol=1e-6, atol=1e-9)  # ortho: parallel
    count = 1
    if perspective and hi > lo * CASCADE_RATIO:
        count = int(min(MAX_CASCADES, math.ceil(math.log(hi / lo) / math.log(CASCADE_RATIO))))
    splits = cascade_splits(lo, hi, count) if count > 1 else np.array([d_near, d_far])
    layers, empty = [], []
    for k in range(len(splits) - 1):
        t0 = (splits[k] - d_near) / (d_far - d_near)
        t1 = (splits[k + 1] - d_near) / (d_far - d_near)
        corners = np.concatenate([near_c + (far_c - near_c) * t0, near_c + (far_c - near_c) * t1])
        layer = _sun_layer(index, light, corners, caster_boxes, receiver_boxes, size)
        if not layer:
            if count == 1:
                return []
            # An empty cascade (nothing to shadow in that slice): a cleared layer, reads lit.
            layer = [ShadowLayer(index, np.eye(4), np.zeros(3), light.axis.copy(), False, 0.0)]
            empty.append(k)
        layers.extend(layer)
    if cascades_out is not None and count > 1:
        cascades_out[index] = ([float(v) for v in splits[1:]], empty)
    return layers


# The frustum's 6 faces over its 8 corners (near 4 then far 4, each indexed 2 * x + y).
_FRUSTUM_FACES = (
    (0, 1, 3, 2),
    (4, 6, 7, 5),
    (0, 4, 5, 1),
    (2, 3, 7, 6),
    (0, 2, 6, 4),
    (1, 5, 7, 3),
)


def _clip_polygon(polygon, axis, bound, sign):
    """The part of a convex polygon (a list of points) where sign * (p[axis] - bound) >= 0."""
    clipped = []
    for a, b in zip(polygon, polygon[1:] + polygon[:1], strict=True):
        a_in, b_in = sign * (a[axis] - bound) >= 0.0, sign * (b[axis] - bound) >= 0.0
        if a_in:
            clipped.append(a)
        if a_in != b_in:
            clipped.append(a + (b - a) * ((bound - a[axis]) / (b[axis] - a[axis])))
    return clipped


def _frustum_in_box(frustum, lo, hi):
    """Points whose bounds are those of the frustum (its 8 corners) cut by the box [lo, hi]:
    each face clipped to the box (Sutherland-Hodgman) and the box's corners inside the
    frustum. Clamping the corners into the box instead (np.clip) loses the box's corners that
    lie inside the frustum: a far corner clamps onto the box's back, the near ones onto a point
    of its front, and the slab between them is cut away."""
    frustum = np.asarray(frustum, dtype=np.float64)
    centre = frustum.mean(axis=0)
    points, planes = [], []
    for face in _FRUSTUM_FACES:
        polygon = [frustum[i] for i in face]
        for axis in range(3):
            polygon = _clip_polygon(polygon, axis, lo[axis], 1.0)
            polygon = _clip_polygon(polygon, axis, hi[axis], -1.0)
        points.extend(polygon)
        # The face's plane, its normal towards the frustum's inside (a degenerate face: none).
        a, b, c, d = (frustum[i] for i in face)
        normal = np.cross(c - a, d - b)
        if np.linalg.norm(normal) > 1e-12:
            normal = normal if np.dot(normal, centre - a) >= 0.0 else -normal
            planes.append((normal / np.linalg.norm(normal), a))
    box = _corners(np.asarray(lo, float)[None], np.asarray(hi, float)[None])[0]
    tolerance = 1e-9 * (1.0 + float(np.abs(frustum).max()))
    for corner in box:
        if all(np.dot(n, corner - a) >= -tolerance for n, a in planes):
            points.append(corner)
    return np.array(points) if points else np.zeros((0, 3))


def _sun_layer(index, light, frustum, caster_boxes, receiver_boxes, size):
    view = look_at(np.zeros(3), light.axis, (0, 0, 1))
    rec = receiver_boxes.reshape(-1, 3)
    frustum = _frustum_in_box(frustum, rec.min(axis=0), rec.max(axis=0))  # the seen receivers
    if not len(frustum):
        return []

    def to_light(points):
        return points @ view[:3, :3].T + view[:3, 3]

    frustum_ls, rec_ls = to_light(frustum), to_light(rec)
    casters_ls = to_light(caster_boxes.reshape(-1, 3))
    region_lo = np.maximum(frustum_ls.min(axis=0), rec_ls.min(axis=0))
    region_hi = np.minimum(frustum_ls.max(axis=0), rec_ls.max(axis=0))
    if np.any(region_hi[:2] <= region_lo[:2]):
        return []
    # The light looks along -z: distances are -z; casters lie towards the light (larger z).
    z_near = -float(casters_ls[:, 2].max()) - 1e-3
    z_far = -float(min(rec_ls[:, 2].min(), casters_ls[:, 2].min())) + 1e-3
    pad = 1e-3 * float(np.max(region_hi[:2] - region_lo[:2]))
    projection = orthographic(
        region_lo[0] - pad,
        region_hi[0] + pad,
        region_lo[1] - pad,
        region_hi[1] + pad,
        z_near,
        z_far,
    )
    vp = projection @ view
    if not _sees_any(vp, caster_boxes).any():
        return []
    extent = float(max(region_hi[0] - region_lo[0], region_hi[1] - region_lo[1])) + 2 * pad
    origin = -view[:3, :3].T @ view[:3, 3]
    return [ShadowLayer(index, vp, origin, light.axis.copy(), False, extent / size)]


# -- planning rule ----------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class ShadowMapNode(PassNode):
    """One layer of the shadow atlas: the layout's casters seen from the layer's light. The
    first layer's pass decides for each layer whether the atlas already holds it (nothing it
    sees changed: map_pass.py layer_signatures), and that layer is then skipped."""

    kind = "shadow_map"
    layer: int
    empty_face: bool  # a cube face or cascade that sees no caster: cleared, reads lit


def plan_shadow_maps(graph, frame, settings):
    layout = frame.shadows
    if not frame.draws or not layout.layers:
        return
    graph.declare(SHADOW_ATLAS, TargetSpec("R32F", persistent=True))
    empty = {(light, face) for light, faces in layout.skipped_faces.items() for face in faces}
    for index, layer in enumerate(layout.layers):
        face = index - layout.first_layer[layer.light_index]
        graph.add(
            ShadowMapNode(
                name=f"shadow[{index}]",
                writes=(SHADOW_ATLAS,),
                layer=index,
                empty_face=(layer.light_index, face) in empty,
            )
        )
