"""Every std140 uniform block the shaders read: its GLSL struct and its packer, from one
description, with the array sizes taken from limits.py. Pure NumPy.

Members are vec4 or mat4 only, so std140 adds no padding and a block is its members' floats
in order; `Std140Block.pack` fills them by name (column-major matrices, as GLSL reads them).
"""

from dataclasses import dataclass

import numpy as np

from . import models
from .limits import (
    INSTANCES_PER_DRAW,
    MAX_SHADOW_MAPS,
    MAX_SHADOW_TILES,
    PRINCIPLED_LUT_NODES,
    SKY_DIRECTIONS,
    UNIFORM_LIGHTS_MAX,
)
from .scene_data import light_size
from .shadows.cube_faces import CUBE_AXES

_WIDTH = {"vec4": 4, "mat4": 16}


@dataclass(frozen=True)
class Member:
    glsl_type: str  # vec4 | mat4
    name: str
    count: int = 0  # array length; 0: a single value
    comment: str = ""

    @property
    def shape(self) -> tuple:
        width = _WIDTH[self.glsl_type]
        return (self.count, width) if self.count else (width,)


@dataclass(frozen=True)
class Std140Block:
    name: str
    members: tuple

    def typedef(self) -> str:
        lines = []
        for m in self.members:
            array = f"[{m.count}]" if m.count else ""
            comment = f" /* {m.comment} */" if m.comment else ""
            lines.append(f"  {m.glsl_type} {m.name}{array};{comment}\n")
        return f"struct {self.name} {{\n" + "".join(lines) + "};\n"

    def zeros(self) -> dict:
        return {m.name: np.zeros(m.shape, np.float32) for m in self.members}

    def pack(self, values: dict) -> np.ndarray:
        """float32 block from {member: array of its shape}; missing members are zero."""
        unknown = set(values) - {m.name for m in self.members}
        if unknown:
            raise KeyError(f"{self.name} has no member {sorted(unknown)}")
        parts = []
        for m in self.members:
            value = values.get(m.name)
            part = np.zeros(m.shape, np.float32) if value is None else np.asarray(value, np.float32)
            if part.shape != m.shape:
                raise ValueError(f"{self.name}.{m.name}: shape {part.shape}, expected {m.shape}")
            parts.append(part.ravel())
        return np.concatenate(parts)


def gl_matrix(m) -> np.ndarray:
    """Column-major float32, as GLSL reads a mat4 (and uniform_float expects)."""
    return np.asarray(m, dtype=np.float32).T.ravel()


# -- per AA sample: the camera, jittered, and the eye for view-dependent models ---------------

FRAME = Std140Block(
    "FrameBlock",
    (
        Member("mat4", "view_matrix"),
        Member("mat4", "view_projection_matrix"),
        Member("vec4", "camera_position", comment="w: 1 perspective, 0 orthographic"),
        Member("vec4", "camera_forward"),
        Member(
            "vec4",
            "sample_info",
            comment="x this AA sample, y the sample count (hashed alpha), zw the image's first "
            "pixel in the frame (a tile's, a border's: pixel hashes)",
        ),
    ),
)


def pack_frame(camera, view_projection, sample=0, samples=1) -> np.ndarray:
    camera_to_world = np.linalg.inv(np.asarray(camera.view_matrix, dtype=np.float64))
    position = np.append(camera_to_world[:3, 3], 0.0 if camera.is_orthographic else 1.0)
    forward = np.append(-camera_to_world[:3, 2] / np.linalg.norm(camera_to_world[:3, 2]), 0.0)
    return FRAME.pack(
        {
            "view_matrix": gl_matrix(camera.view_matrix),
            "view_projection_matrix": gl_matrix(view_projection),
            "camera_position": position.astype(np.float32),
            "camera_forward": forward.astype(np.float32),
            "sample_info": np.array([sample, samples, *camera.pixel_origin], np.float32),
        }
    )


# -- the frame's lights (shaders/lighting/lights.glsl) ---------------------------------------

KIND_CODES = {"POINT": 0, "SUN": 1, "SPOT": 2, "AREA": 3}
# A light's record: these vec4s, in the LightBlock's arrays or the light table's texels
# (core/light_table.py), read through shaders/lighting/lights_data.glsl.
LIGHT_RECORD = ("position_kind", "axis", "intensity", "shape", "spot_x", "spot_y", "spot_z")
LIGHTS = Std140Block(
    "LightBlock",
    tuple(Member("vec4", name, UNIFORM_LIGHTS_MAX) for name in LIGHT_RECORD)
    + (
        Member("vec4", "ambient_count", comment="rgb: world radiance, w: light count"),
        Member("vec4", "grid_origin", comment="the light grid: xyz its corner, w 1 / cell size"),
        Member("vec4", "grid_dims", comment="xyz cells per axis, w 1 where its lists cull"),
        Member(
            "vec4",
            "grid_lists",
            comment="x its cells' first texel, y its lists', z its far field's (0: none)",
        ),
        Member("vec4", "far_origin", comment="the far field's grid: xyz corner, w 1 / cell"),
        Member("vec4", "far_dims", comment="xyz its cells per axis"),
    ),
)


def light_records(lights, disc_samples=0, reach_sq=None) -> np.ndarray:
    """(n, len(LIGHT_RECORD), 4) float32: each light's record. `disc_samples`: directions the
    glossy lobes take over each sized light's disc (lights.glsl light_disc_direction), a count
    the shader reads at run time so its loop compiles once (unrolled per light, it multiplied
    the compile time 12-fold); `reach_sq`: each light's reach squared (light_table.py; 0: it
    reaches everywhere), intensity.w."""
    records = np.zeros((len(lights), len(LIGHT_RECORD), 4), np.float32)
    for i, light in enumerate(lights):
        r = records[i]
        r[0, :3], r[0, 3] = light.position, KIND_CODES[light.kind]
        r[1, :3], r[1, 3] = light.axis, light.soft_radius_sq
        r[2, :3] = light.intensity
        # z: the disc (or a sun's cone) glossy lobes integrate over, w: its directions (a soft
        # disc is the one with axis.w = radius^2 > 0).
        size = light_size(light)
        count = disc_samples if size > 0.0 else 0
        r[3] = (light.spot_cos_half, light.spot_smooth, size, float(count))
        r[4, :3], r[5, :3], r[6, :3] = light.spot_frame
        if light.kind == "AREA":  # its emitter (area_light_sample.glsl)
            r[4, :3], r[5, :3] = light.half_x, light.half_y
            r[6, :3] = (float(light.ellipse), light.area, 0.0)
    if reach_sq is not None:
        records[:, 2, 3] = reach_sq
    return records


def pack_lights(lights, ambient, disc_samples=0, reach_sq=None, table=None) -> np.ndarray:
    """The frame's light block: its lights' records where they fit (UNIFORM_LIGHTS_MAX), else
    only their count and where the light table (`table`: a light_table.TableLayout) holds
    the records, the grid and the far field."""
    v = LIGHTS.zeros()
    if len(lights) <= UNIFORM_LIGHTS_MAX:
        records = light_records(lights, disc_samples, reach_sq)
        for m, name in enumerate(LIGHT_RECORD):
            v[name][: len(lights)] = records[:, m]
    elif table is None:
        raise ValueError(f"{len(lights)} lights need the light table's layout")
    v["ambient_count"][:3] = ambient
    v["ambient_count"][3] = len(lights)
    plan = table.plan if table is not None else None
    if plan is not None and plan.grid is not None:
        v["grid_origin"][:] = (*plan.grid.origin, 1.0 / plan.grid.cell)
        v["grid_dims"][:] = (*plan.grid.dims, 1.0 if plan.lists else 0.0)
        v["grid_lists"][:3] = (table.cells_first, table.lists_first, table.far_first)
        if plan.far is not None:
            v["far_origin"][:] = (*plan.far.origin, 1.0 / plan.far.cell)
            v["far_dims"][:3] = plan.far.dims
    return LIGHTS.pack(v)


# -- one instanced draw's instances (shaders/surface/surface_vert.glsl) -------------------------

INSTANCES = Std140Block(
    "InstanceBlock",
    (
        Member("mat4", "model", INSTANCES_PER_DRAW, "object -> world"),
        Member("vec4", "normal_x", INSTANCES_PER_DRAW, "the normal matrix's columns"),
        Member("vec4", "normal_y", INSTANCES_PER_DRAW),
        Member("vec4", "normal_z", INSTANCES_PER_DRAW),
    ),
)


def pack_instances(models, normals) -> np.ndarray:
    """Up to INSTANCES_PER_DRAW instances: `models` (k, 4, 4), `normals` (k, 3, 3)."""
    v = INSTANCES.zeros()
    k = len(models)
    if k > INSTANCES_PER_DRAW:
        raise ValueError(f"{k} instances, at most {INSTANCES_PER_DRAW} per draw")
    v["model"][:k] = np.transpose(np.asarray(models, np.float32), (0, 2, 1)).reshape(k, 16)
    for column, name in enumerate(("normal_x", "normal_y", "normal_z")):
        v[name][:k, :3] = np.asarray(normals, np.float32)[:, :, column]
    return INSTANCES.pack(v)


# -- one material's parameters (shaders/lighting/shading.glsl, generated in variant.py) ------

MATERIAL = Std140Block(
    "MaterialBlock",
    (
        Member("vec4", "base_color", comment="rgb: diffuse colour where no texture is linked"),
        Member("vec4", "specular_color", comment="rgb"),
        Member("vec4", "weights", comment="x kd, y ks, z exponent n, w Minnaert m"),
        Member("vec4", "roughness", comment="x Oren-Nayar A, y Oren-Nayar B, z Ward sigma"),
        Member("vec4", "anisotropy", comment="x Ward sigma_x, y Ward sigma_y"),
        Member("vec4", "anisotropy_direction", comment="xyz object space: T = N x direction"),
        Member(
            "vec4", "surface_detail", comment="x normal map strength, y coat normal map strength"
        ),
        # The Principled BSDF (addon/reference/principled.py prepare()):
        Member("vec4", "principled", comment="x metallic, y alpha, z eta, w F0(eta)"),
        Member("vec4", "principled_f0t", comment="rgb tinted F0, w E_avg"),
        Member("vec4", "principled_spec_fss", comment="rgb specular Fss, w transmission"),
        Member("vec4", "principled_metal_tint", comment="rgb F82 tint"),
        Member("vec4", "principled_coat", comment="x weight, y alpha, z IOR"),
        Member("vec4", "principled_coat_fss", comment="x Fss, y E_avg, z F0; w spec z (tables)"),
        Member("vec4", "principled_coat_tint", comment="rgb"),
        Member("vec4", "principled_emission", comment="rgb radiance, w strength (graph)"),
        Member("vec4", "principled_sheen", comment="x weight, y roughness"),
        Member(
            "vec4",
            "principled_inputs",
            comment="x IOR, y Specular IOR Level, z coat rough, w glossy multiscatter",
        ),
        Member("vec4", "principled_sheen_tint", comment="rgb"),
        Member(
            "vec4",
            "principled_aniso",
            comment="x anisotropic, y rotation (turns), z diffuse roughness, w roughness",
        ),
        Member("vec4", "principled_lut", PRINCIPLED_LUT_NODES, "x E, y coat E, z s, w coat s (16)"),
    ),
)


def pack_material(material) -> np.ndarray:
    """Base colour, then every model parameter into the slot models.PARAMETERS gives it."""
    v = MATERIAL.zeros()
    v["base_color"][:3] = material.base_color[:3]
    v["surface_detail"][:2] = material.normal_strength, material.coat_normal_strength
    for parameter in models.PARAMETERS.values():
        if parameter.slot is None:
            continue
        member, first = parameter.slot
        values = parameter.components(getattr(material, parameter.name))
        v[member][first : first + len(values)] = values
    if material.principled is not None:
        _pack_principled(v, material.principled)
    return MATERIAL.pack(v)


def _pack_principled(v, principled):
    from ..reference.principled import prepare

    c = prepare(principled)
    v["base_color"][:3] = c["base"]
    v["weights"][:2] = (1.0, 0.0)  # the layers weigh diffuse and specular themselves
    v["principled"][:] = (c["metallic"], c["alpha"], c["eta"], c["f0_eta"])
    v["principled_f0t"][:] = (*c["f0t"], c["e_avg"])
    v["principled_spec_fss"][:] = (*c["spec_fss"], c["transmission"])
    v["principled_metal_tint"][:3] = np.minimum(principled.specular_tint[:3], 1.0)
    v["principled_coat"][:3] = (c["coat_weight"], c["coat_alpha"], c["coat_ior"])
    v["principled_coat_fss"][:] = (
        c["coat_fss"],
        c["coat_e_avg"],
        c["coat_f0"],
        c["f0_eta"] ** 0.25,
    )
    v["principled_coat_tint"][:3] = c["coat_tint"]
    v["principled_emission"][:] = (*c["emission"], principled.emission_strength)
    v["principled_sheen"][:2] = (c["sheen_weight"], c["sheen_roughness"])
    v["principled_inputs"][:] = (
        principled.ior,
        principled.specular_ior_level,
        np.clip(principled.coat_roughness, 0.0, 1.0),
        float(principled.glossy == "MULTI_GGX"),
    )
    v["principled_sheen_tint"][:3] = np.maximum(principled.sheen_tint[:3], 0.0)
    v["principled_aniso"][:] = (
        c["anisotropic"],
        c["anisotropic_rotation"],
        c["diffuse_roughness"],
        c["roughness"],
    )
    lut = v["principled_lut"]
    lut[:, 0], lut[:, 1] = c["e_row"], c["coat_e_row"]
    lut[:16, 2], lut[:16, 3] = c["s_row"], c["coat_s_row"]


# -- shadow maps (shaders/shadows/shadows.glsl) ------------------------------------------------

SHADOW = Std140Block(
    "ShadowBlock",
    (
        Member("mat4", "map_matrix", MAX_SHADOW_MAPS, "world -> the map's clip space"),
        Member("vec4", "map_origin", MAX_SHADOW_MAPS, "w: 0 orthographic, 1 perspective, 2 a cube"),
        Member(
            "vec4",
            "map_axis",
            MAX_SHADOW_MAPS,
            "w: texel world size (at distance 1 if perspective; a cube's from its tiles)",
        ),
        Member(
            "vec4",
            "layer_tile",
            MAX_SHADOW_TILES,
            "its tile in the atlas: x, y first texel, z size (0: no map, lit), w page",
        ),
        Member("vec4", "cube_right", 6, "each cube face's view axes (map_plan.CUBE_FACES)"),
        Member("vec4", "cube_up", 6),
        Member("vec4", "cube_forward", 6),
        Member(
            "vec4",
            "light_layers",
            UNIFORM_LIGHTS_MAX,
            "x first tile (-1 none), y count, z light radius, w first map",
        ),
        Member(
            "vec4", "cascade_far", UNIFORM_LIGHTS_MAX, "sun cascades: each one's far view depth"
        ),
        Member("vec4", "bias", comment="x constant, y slope, z normal offset (texels)"),
        Member("vec4", "filter_params", comment="x kernel radius (texels)"),
    ),
)
# What a cleared shadow-map texel holds: no caster, lit (shadows.glsl LUCENT_SHADOW_CLEAR).
SHADOW_CLEAR = 1.0e30


def shadow_light_rows(layout, lights) -> tuple:
    """((n, 4) light layers, (n, 4) cascade depths): each light's shadow, as the ShadowBlock's
    per-light members (up to UNIFORM_LIGHTS_MAX lights) or the light table hold it."""
    light_layers = np.zeros((len(lights), 4), np.float32)
    light_layers[:, 0] = -1.0
    cascade_far = np.full((len(lights), 4), SHADOW_CLEAR, np.float32)
    if layout is None:
        return light_layers, cascade_far
    for light_index, first in layout.first_layer.items():
        light = lights[light_index]
        radius = light.angular_radius if light.kind == "SUN" else light.radius
        light_layers[light_index] = (
            first,
            layout.layer_count[light_index],
            radius,
            layout.first_map[light_index],
        )
    for light_index, (far, _empty) in layout.cascade_far.items():
        cascade_far[light_index, : len(far)] = far
    return light_layers, cascade_far


def pack_shadow(layout, lights, settings) -> np.ndarray:
    v = SHADOW.zeros()
    for i, layer in enumerate(layout.maps):
        v["map_matrix"][i] = gl_matrix(layer.view_projection)
        kind = 2.0 if layer.cube_face >= 0 else 1.0 if layer.perspective else 0.0
        v["map_origin"][i] = (*layer.origin, kind)
        v["map_axis"][i] = (*layer.axis, layer.texel_scale)
    for i, layer in enumerate(layout.layers):
        page, x, y, tile = layer.tile
        v["layer_tile"][i] = (x, y, tile, page)
    for face, (right, up, forward) in enumerate(CUBE_AXES):
        v["cube_right"][face, :3], v["cube_up"][face, :3] = right, up
        v["cube_forward"][face, :3] = forward
    v["light_layers"][:, 0] = -1.0
    v["cascade_far"][:] = SHADOW_CLEAR
    if len(lights) <= UNIFORM_LIGHTS_MAX:  # else the light table holds them
        rows = shadow_light_rows(layout, lights)
        v["light_layers"][: len(lights)], v["cascade_far"][: len(lights)] = rows
    v["bias"][:] = (
        settings.shadow_bias_constant,
        settings.shadow_bias_slope,
        settings.shadow_normal_offset,
        0.0,
    )
    v["filter_params"][0] = settings.shadow_kernel_radius
    return SHADOW.pack(v)


SHADOW_PASS = Std140Block(
    "ShadowPassBlock",
    (
        Member("mat4", "view_projection"),
        Member("vec4", "origin", comment="w: 1 perspective, 0 orthographic"),
        Member("vec4", "axis"),
    ),
)


def pack_shadow_pass(layer) -> np.ndarray:
    return SHADOW_PASS.pack(
        {
            "view_projection": gl_matrix(layer.view_projection),
            "origin": (*layer.origin, 1.0 if layer.perspective else 0.0),
            "axis": (*layer.axis, 0.0),
        }
    )


# -- the world occlusion's sky maps (shaders/world/sky_occlusion_frag.glsl) -------------------

SKY = Std140Block(
    "SkyBlock",
    (
        Member("mat4", "view_to_world", comment="the camera's view space to world"),
        Member("mat4", "view_projection", SKY_DIRECTIONS, "world -> each map's clip space"),
        Member("vec4", "axis", SKY_DIRECTIONS, "xyz along the light, w texel size (world)"),
        Member("vec4", "direction", SKY_DIRECTIONS, "xyz towards the sky, w share of light"),
    ),
)


def pack_sky(view_to_world, layout, shares) -> np.ndarray:
    """The block of `layout` (sky_plan.SkyLayout) with each direction's share of the world's
    light (`shares`, summing to 1)."""
    v = SKY.zeros()
    v["view_to_world"] = gl_matrix(view_to_world)
    for k, layer in enumerate(layout.layers):
        v["view_projection"][k] = gl_matrix(layer.view_projection)
        v["axis"][k] = (*layer.axis, layer.texel_scale)
        v["direction"][k] = (*layout.directions[k], shares[k])
    return SKY.pack(v)


# -- planar projected shadows (shaders/shadows/planar_shadow_*.glsl) --------------------------

PLANAR_PASS = Std140Block(
    "PlanarPassBlock",
    (
        Member("mat4", "view_projection"),
        Member("vec4", "plane", comment="n.x + d = 0, n unit"),
        Member("vec4", "light", comment="(position, 1) or (-direction, 0)"),
    ),
)


def homogeneous_light(light) -> np.ndarray:
    """(position, 1), or (-direction, 0) for a sun: the planar pass's convention (towards
    the light; shadows/volume_geometry.py's volumes use the sun's axis itself)."""
    if light.kind == "SUN":
        return np.append(-np.asarray(light.axis, dtype=np.float64), 0.0)
    return np.append(np.asarray(light.position, dtype=np.float64), 1.0)


# |plane . light| below this: the light lies in the plane (it casts no shadow onto it).
LIGHT_IN_PLANE_EPSILON = 1e-9


def light_in_plane(plane, light) -> bool:
    """Whether `light` lies in `plane` (a point light on it, a sun parallel to it)."""
    return (
        abs(float(np.asarray(plane, np.float64) @ homogeneous_light(light)))
        < LIGHT_IN_PLANE_EPSILON
    )


def pack_planar_pass(view_projection, plane, light) -> np.ndarray:
    """The plane is flipped to face the light, so P.L > 0."""
    light_h = homogeneous_light(light)
    plane = np.asarray(plane, dtype=np.float64)
    if plane @ light_h < 0.0:
        plane = -plane
    return PLANAR_PASS.pack(
        {
            "view_projection": gl_matrix(view_projection),
            "plane": plane.astype(np.float32),
            "light": light_h.astype(np.float32),
        }
    )


# -- per draw of the motion buffer (core/post/motion_pass.py) ---------------------------------

MOTION = Std140Block(
    "MotionBlock",
    (
        Member("mat4", "current", comment="object to clip space as the frame draws it"),
        Member("mat4", "open", comment="... at the shutter's opening"),
        Member("mat4", "close", comment="... at its closing"),
        Member("vec4", "depth_row", comment="dot with the object-space point: camera depth"),
        Member("vec4", "size", comment="xy: the frame in pixels"),
    ),
)


def pack_motion(current, opened, closed, depth_row, width, height) -> np.ndarray:
    return MOTION.pack(
        {
            "current": gl_matrix(current),
            "open": gl_matrix(opened),
            "close": gl_matrix(closed),
            "depth_row": np.asarray(depth_row, np.float32),
            "size": np.array([width, height, 0.0, 0.0], np.float32),
        }
    )
