"""The scene snapshot: everything a frame needs, as plain NumPy arrays and dataclasses.

Built from Blender's depsgraph by `addon/snapshot/`, consumed by the renderer core. Keeping this
boundary plain is what lets F12, `blender -b` and the viewport share one renderer.
"""

import dataclasses
import zlib
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np


@dataclass
class MeshData:
    """One evaluated mesh, expanded to corners (one GPU vertex per face corner)."""

    key: tuple
    positions: np.ndarray  # (corners, 3) float32, object space
    normals: np.ndarray  # (corners, 3) float32, Blender's corner normals (flat/smooth/custom)
    uvs: np.ndarray | None  # (corners, 2) float32, the render UV map
    tangents: np.ndarray | None  # (corners, 4) float32, MikkTSpace tangent + bitangent sign
    face_normals: np.ndarray | None  # (corners, 3) float32, the polygon's normal (flat shading)
    triangles: np.ndarray  # (tris, 3) uint32 corner indices, sorted by material slot
    material_ranges: list  # [(slot, first_triangle, triangle_count)]
    bounds_min: np.ndarray  # (3,) object-space box
    bounds_max: np.ndarray
    colors: np.ndarray | None = None  # (corners, 4) float32, a colour attribute, scene-linear
    generated: np.ndarray | None = None  # (corners, 3) float32, in the mesh's texture space
    extra_uvs: tuple = ()  # ((corners, 2) float32, ...): the materials' other UV maps

    @property
    def triangle_count(self) -> int:
        return len(self.triangles)

    @cached_property
    def checksum(self) -> tuple:
        """What the geometry is, independent of the key's pointers (valid across depsgraphs):
        reused GPU results (shadow maps) compare this."""
        return (
            len(self.positions),
            zlib.adler32(np.ascontiguousarray(self.positions).tobytes()),
            zlib.adler32(np.ascontiguousarray(self.triangles).tobytes()),
        )


@dataclass
class TextureData:
    """An image a material samples, rows bottom-up: float images as float32 `pixels`
    (scene-linear), 8-bit images as their 8-bit `texels8` (RGBA8 on the GPU, a quarter of the
    memory), with `srgb` when the shader decodes the sRGB transfer per texel."""

    key: str
    pixels: np.ndarray | None = None  # (height, width, 4) float32
    texels8: np.ndarray | None = None  # (height, width, 4) uint8
    srgb: bool = False
    # The colour premultiplied by alpha, as Cycles stores an 8-bit image (its Color output is
    # unassociated again after filtering where the node's Alpha is linked).
    associated: bool = False

    @property
    def shape(self) -> tuple:
        """(height, width) of level 0."""
        data = self.pixels if self.pixels is not None else self.texels8
        return data.shape[:2]

    @property
    def texel_bytes(self) -> int:
        return 16 if self.pixels is not None else 4


@dataclass(frozen=True)
class PrincipledData:
    """A Principled BSDF's inputs (unlinked values; Blender 4.2+ names), shaded as Cycles
    shades them (shaders/lighting/principled.glsl)."""

    base_color: tuple = (0.8, 0.8, 0.8)
    metallic: float = 0.0
    roughness: float = 0.5
    ior: float = 1.5
    specular_ior_level: float = 0.5
    specular_tint: tuple = (1.0, 1.0, 1.0)
    transmission: float = 0.0
    coat_weight: float = 0.0
    coat_roughness: float = 0.03
    coat_ior: float = 1.5
    coat_tint: tuple = (1.0, 1.0, 1.0)
    emission: tuple = (0.0, 0.0, 0.0)  # Emission Color x Emission Strength
    emission_strength: float = 0.0  # times the Emission Color graph, where it has one
    sheen_weight: float = 0.0
    sheen_roughness: float = 0.5
    sheen_tint: tuple = (1.0, 1.0, 1.0)
    anisotropic: float = 0.0
    anisotropic_rotation: float = 0.0  # turns about N (1 = 360 degrees)
    diffuse_roughness: float = 0.0  # Blender 4.3+; > 0: Cycles' Oren-Nayar
    # A Glossy BSDF: the only lobe is GGX with a constant Fresnel of the (base) colour, with
    # Cycles' energy compensation ("MULTI_GGX") or without ("GGX"); None: a Principled BSDF.
    glossy: str | None = None


# What a Principled coat's normal is (MaterialData.coat_normal).
COAT_NORMALS = ("SMOOTH", "SHADING", "MAP")


@dataclass
class MaterialData:
    """One diffuse and one specular model with their colours and weights (thesis 6.5-6.6)."""

    key: str
    name: str = ""  # the material's own name (Cryptomatte's; `key` names its library too)
    pass_index: int = 0  # the material's Pass Index (the Material Index pass)
    base_color: tuple = (0.8, 0.8, 0.8, 1.0)
    base_color_graph: object = None  # material_ir expression; None: base_color
    emission_graph: object = None  # material_ir expression of the Emission Color; None: constant
    roughness_graph: object = None  # Principled Roughness / Metallic from the node graph
    metallic_graph: object = None
    # Other linked Principled inputs: ((name in material_ir.PRINCIPLED_GRAPH_INPUTS, graph), ...)
    input_graphs: tuple = ()
    # The material's AOV Output nodes: ((AOV name, Color graph, Value graph), ...), what it
    # writes to the view layer's shader AOVs of that name (core/aovs.py).
    aov_graphs: tuple = ()
    texture_slots: tuple = ()  # TextureData keys the graphs' ImageSample slots name
    normal_texture: str | None = None  # TextureData key of a Normal Map node's image
    normal_strength: float = 1.0
    normal_space: str = "TANGENT"  # the node's space (TANGENT, OBJECT, WORLD, BLENDER_*)
    normal_map_method: str = "PER_PIXEL"  # or VERTEX_LIGHT_SPACE (thesis 7.1.3)
    # The Principled coat's normal (COAT_NORMALS): SMOOTH (an unlinked Coat Normal), SHADING
    # (the same output as the BSDF's Normal) or MAP (a Normal Map node of its own, below).
    coat_normal: str = "SMOOTH"
    coat_normal_texture: str | None = None
    coat_normal_strength: float = 1.0
    coat_normal_space: str = "TANGENT"
    # Cycles' Bump Map Correction (material.cycles): glossy lobes keep their mirror direction
    # above the triangle (principled.glsl ensure_valid_specular_reflection).
    bump_map_correction: bool = True
    anisotropic_tangent: str = "RADIAL_Z"  # the Principled Tangent's (variant.ANISOTROPIC_TANGENTS)
    bump_graph: object = None  # a Bump node's Height (scalar material_ir); None: no bump
    # its (Strength, Distance negated by Invert, Filter Width[, in object space: a
    # Displacement node's, its distance scaled with the object])
    bump: tuple = (1.0, 1.0, 1.0)
    # The bump height's (lowest, highest) offset in world units where a Displacement moves
    # Cycles' geometry: its relief drawn by parallax occlusion mapping; (): bumped only.
    parallax: tuple = ()
    parallax_options: object = None  # a surface.parallax_options.ParallaxOptions where parallax
    uv_map: str | None = None  # None: the mesh's active render UV map
    extra_uv_maps: tuple = ()  # other UV maps the graphs name (TexCoord.uv_map k: the k-th)
    # A second BSDF mixed or added to this one (a MaterialData with a Principled closure stack
    # and its graphs), and the two shaders' weights (material_ir scalars); None: one BSDF.
    second: object = None
    mix_weights: tuple = ()
    color_attribute: str | None = None  # read by a graph ("": the render colour attribute)
    needs_generated: bool = False  # a graph reads the Generated texture coordinate
    needs_tangents: bool = False
    diffuse_model: str = "LAMBERT"  # LAMBERT | OREN_NAYAR | MINNAERT
    specular_model: str = "NONE"  # NONE | PHONG | BLINN_PHONG | SCHLICK | WARD_ISO | WARD_ANISO
    shading_method: str = "PER_PIXEL"  # FLAT | GOURAUD | PER_PIXEL | HYBRID
    diffuse_weight: float = 1.0
    specular_color: tuple = (1.0, 1.0, 1.0)
    specular_weight: float = 0.0
    roughness: float = 0.0  # Oren-Nayar sigma, radians
    minnaert_m: float = 1.0
    exponent: float = 50.0  # Phong, Blinn-Phong, Schlick
    ward_sigma: float = 0.2
    ward_sigma_x: float = 0.1
    ward_sigma_y: float = 0.3
    anisotropy_direction: tuple = (0.0, 0.0, 1.0)
    ward_exact: bool = True  # False: the thesis's cheaper anisotropic exponent
    energy_normalized: bool = False
    per_vertex_half_vector: bool = False  # True: the thesis's interpolated Blinn-Phong H
    environment_mapping: str = "NONE"  # models.ENVIRONMENT_MAPPINGS
    reflectivity: float = 0.5
    embm_scale: float = 0.3183
    principled: PrincipledData | None = None  # set: Cycles' Principled BSDF, not the models
    # The Principled Alpha (a scalar material_ir expression; None: opaque) and how it renders:
    # "HASHED" (the material's Render Method Dithered) or "BLENDED".
    alpha_graph: object = None
    alpha_mode: str = "HASHED"
    transparency_overlap: bool = True  # blended: False draws only the object's front layer
    backface_culling: bool = False  # the material's Backface Culling (camera)
    transparent_shadow: bool = True  # its alpha lets light through shadow maps
    cel_bands: int = 0  # NPR (material.lucent.cel_bands): each light's diffuse in tones; 0 off

    @property
    def needs_face_normals(self) -> bool:
        return self.shading_method == "FLAT"


@dataclass
class InstanceData:
    mesh_key: tuple
    matrix_world: np.ndarray  # (4, 4) float64
    materials: tuple  # MaterialData key per slot (None: default material)
    holdout: bool = False
    name: str = ""
    casts_shadow: bool = True  # Blender's object shadow visibility
    visible_camera: bool = True  # False: only in shadows (camera ray visibility off)
    shadow_receiver: bool = False  # object.lucent.shadow_receiver: gets planar shadows
    motion_key: tuple = ()  # (object name, persistent id): the same instance at other times
    pass_index: int = 0  # the object's Pass Index (the Object Index pass)
    asset_name: str = ""  # Cryptomatte's asset: the name of the object's topmost parent
    light_group: str = ""  # the object's Light Group: its emission's (core/light_groups.py)
    # Level of detail (core/level_of_detail.py): (the lower-detail mesh's key, the share of
    # the frame's height below which it is drawn), or () for none.
    lod: tuple = ()


@dataclass
class LightData:
    """A light in radiometric units (see core/light_units.py for the conversion)."""

    kind: str  # 'POINT' | 'SUN' | 'SPOT' | 'AREA'
    position: np.ndarray  # (3,) world
    axis: np.ndarray  # (3,) unit direction the light shines along
    intensity: np.ndarray  # (3,) W/sr (point, spot, area on axis) or W/m^2 (sun)
    spot_cos_half: float = -1.0
    spot_smooth: float = 0.0
    # Rows map (P - position) into the spot's local frame divided by the object scale.
    spot_frame: np.ndarray = field(default_factory=lambda: np.eye(3))
    radius: float = 0.0
    soft_radius_sq: float = 0.0  # radius^2 when Blender's soft falloff applies, else 0
    angular_radius: float = 0.0  # sun: tan(angle / 2), the PCSS penumbra per unit distance
    # An area light's half extents (world: its local x and y times half its scaled size) and
    # shape (shaders/lighting/area_lights.glsl); `radius` is then the disc of equal area's.
    half_x: np.ndarray = field(default_factory=lambda: np.zeros(3))
    half_y: np.ndarray = field(default_factory=lambda: np.zeros(3))
    ellipse: bool = False
    casts_shadow: bool = True
    # Its reach where the user set one (EEVEE's Custom Distance); 0: none (core/light_table.py).
    cutoff_distance: float = 0.0
    name: str = ""
    light_group: str = ""  # the light object's Light Group (core/light_groups.py)

    @property
    def area(self) -> float:
        size = float(np.linalg.norm(self.half_x) * np.linalg.norm(self.half_y))
        return size * (np.pi if self.ellipse else 4.0)


def light_size(light) -> float:
    """The disc (a sun: tan of its half angle; an area light: the disc of its area) glossy
    lobes integrate over."""
    return light.angular_radius if light.kind == "SUN" else light.radius


@dataclass
class CameraData:
    """View and projection as Blender computes them for this camera and output size."""

    view_matrix: np.ndarray  # (4, 4) world -> camera
    projection_matrix: np.ndarray  # (4, 4) OpenGL clip space
    width: int
    height: int
    is_orthographic: bool = False
    lens: object = None  # a camera_lens.LensData: depth of field; None: a pinhole
    # A camera of a part of the frame (a render border, a tile): the whole frame's projection,
    # from which what must not change from part to part is planned (shadow maps, the lights'
    # discs, the variants), and the part's first pixel in the frame (the pixel hashes').
    frame_projection: np.ndarray = None  # None: projection_matrix
    pixel_origin: tuple = (0, 0)
    frame_size: tuple = None  # the whole frame's (width, height); None: (width, height)

    @property
    def whole_frame_projection(self) -> np.ndarray:
        """The whole frame's projection (this camera's where it is the whole frame)."""
        projection = (
            self.projection_matrix if self.frame_projection is None else self.frame_projection
        )
        return np.asarray(projection, dtype=np.float64)

    @property
    def frame_height(self) -> int:
        """The whole frame's height in pixels."""
        return self.frame_size[1] if self.frame_size else self.height

    @property
    def frame_view_projection(self) -> np.ndarray:
        """The whole frame's view-projection (this camera's where it is the whole frame)."""
        return self.whole_frame_projection @ np.asarray(self.view_matrix)


@dataclass
class RenderSettings:
    aa_samples: int = 8
    aa_shading: str = "SAMPLE"  # SAMPLE: shade every AA sample; PIXEL: once a pixel (decoupled)
    # A frame drawn in parts (motion blur's time steps): this part's first sample's index in
    # the frame, and the frame's samples (0: aa_samples); surface/sample_camera.py.
    sample_base: int = 0
    sample_total: int = 0
    # The data passes the view layer asks for (core/passes.py DATA_PASS_KEYS), and the world's
    # mist settings where Mist is one (passes.MistOptions).
    data_passes: tuple = ()
    mist: object = None
    cryptomatte: object = None  # cryptomatte.CryptoOptions where the view layer asks for it
    aovs: tuple = ()  # the view layer's shader AOVs (aovs.ShaderAov)
    light_groups: tuple = ()  # the view layer's light groups' names (core/light_groups.py)
    # The Vector pass's motion (post_options.MotionVelocity: the scene a frame before as its
    # opening, a frame after as its closing; the whole frame's view-projections), or None.
    vector_motion: object = None
    filter_size: float = 1.5  # Blender's pixel filter width, in pixels
    film_transparent: bool = False
    use_depth_pass: bool = False
    shadow_method: str = "MAP"
    shadow_filter: str = "PCSS"  # NONE | PCF | POISSON | PCSS
    # SAMPLE: the shadow maps looked up at every AA sample; PIXEL: once at each pixel's
    # centre (core/shadows/visibility_plan.py)
    shadow_evaluation: str = "SAMPLE"
    shadow_map_size: int = 2048
    # FIXED: every map shadow_map_size; SCREEN: fitted to its receivers' pixels, up to it
    # (core/shadows/atlas_tiles.py)
    shadow_resolution: str = "FIXED"
    shadow_kernel_radius: float = 1.0  # PCF: (2r+1)^2 texels; Poisson: disc radius in texels
    # Bias in texels at the receiver (shadows.glsl); defaults measured in docs/SHADOWS.md.
    shadow_bias_constant: float = 1.0
    shadow_bias_slope: float = 1.0
    shadow_normal_offset: float = 1.5
    texture_budget_mb: int = 2048  # GPU memory for image textures (mip atlases)
    # Past UNIFORM_LIGHTS_MAX lights: the radiance below which a light is culled (Blender's
    # scene.eevee.light_threshold) and how (scene.lucent.light_culling: GRID | NONE).
    instancing: bool = True  # instances of one mesh and material in one draw
    occlusion_culling: bool = True  # draws hidden behind big opaque ones not shaded
    light_threshold: float = 0.01
    light_culling: str = "GRID"
    light_size_samples: int = 4  # glossy lobes over each sized light's disc (lights.glsl)
    world_lobe_samples: int = 16  # glossy lobes over an HDRI world (0: the split sum)
    world_occlusion: bool = False  # occlusion of the world's light
    world_occlusion_method: str = "SKY_MAPS"  # SKY_MAPS (world/sky_plan.py) | SCREEN (GTAO)
    world_suns: int = 4  # the world's brightest regions taken out as suns (world_sun.py)
    # Post-processing (core/post/): None or "NONE" where off, so a frame plans no pass for it.
    bloom: object = None  # post_options.BloomOptions
    auto_exposure: object = None  # post_options.ExposureOptions
    color_grade: str = "NONE"  # NONE | GREYSCALE | SEPIA | LUT
    color_lut: object = None  # post_options.LutData where the grade is LUT
    outline: object = None  # post_options.OutlineOptions
    dof_gather: object = None  # post_options.DofGatherOptions: gathered, not accumulated
    trail_alpha: float = 0.0  # the viewport's motion trail: the history's weight (0: none)
    motion_velocity: object = None  # post_options.MotionVelocity: blur reconstructed


@dataclass
class WorldData:
    """The world's light: a constant radiance, or a colour graph of the direction
    (material_ir, its images on the slots `texture_slots`) that the world-light pass bakes."""

    color: np.ndarray  # scene-linear radiance where `graph` is None
    graph: object = None
    texture_slots: tuple = ()  # TextureData keys, in the graph's slot order
    camera_visible: bool = True  # Cycles' world ray visibility (cycles_visibility.camera)
    # Camera rays read the images this far down their mip chains (0 sharp, 1 the coarsest
    # level): the Material Preview Look's Blur; its light is unchanged.
    background_blur: float = 0.0
    occlusion_distance: float = 10.0  # world.light_settings.distance: the AO search radius
    # The sun taken out of the graph's bake as a light (core/world/world_sun.py): Blender's
    # world.sun_threshold (0: none), sun_angle (its diameter) and use_sun_shadow.
    sun_threshold: float = 0.0
    sun_angle: float = 0.0
    sun_shadow: bool = True
    light_group: str = ""  # the world's Light Group (core/light_groups.py)

    @property
    def is_black(self) -> bool:
        return self.graph is None and not np.any(self.color > 0.0)


@dataclass
class SceneSnapshot:
    meshes: dict = field(default_factory=dict)  # key -> MeshData
    instances: list = field(default_factory=list)  # [InstanceData]
    materials: dict = field(default_factory=dict)  # key -> MaterialData
    textures: dict = field(default_factory=dict)  # key -> TextureData
    lights: list = field(default_factory=list)  # [LightData]
    world: "WorldData" = field(default_factory=lambda: WorldData(color=np.zeros(3)))
    warnings: list = field(default_factory=list)
    # What planning derives from this snapshot alone and keeps while it lives (the viewport
    # keeps a snapshot over redraws): the light grid, by its settings (core/light_table.py).
    derived: dict = field(default_factory=dict, compare=False, repr=False)

    def replace(self, **changes) -> "SceneSnapshot":
        """A copy with `changes` (the same meshes, materials and images; nothing derived)."""
        return dataclasses.replace(self, derived={}, **changes)

    @property
    def world_color(self) -> np.ndarray:
        """The world's constant radiance (black where it is a graph: lit by the maps)."""
        return self.world.color
