"""SurfaceVariant: the one description of a surface shader, turned into defines, bindings,
library files and the GLSL that is generated per slot. Pure Python (the create-info is built
from it in surface/surface_shader.py), hashable, so it is the shader cache's key.

Generated, not written by hand, so no limit has to be matched between Python and GLSL:
- the material's model dispatch (material_diffuse / material_specular / tangent frame) from
  models.py: a shader holds only the models its material uses (thesis 6.5-6.6);
- one screen-space shadow mask sampler per mask light, and the factor that reads them;
- one interpolated half vector per light up to limits.VERTEX_HALF_MAX;
- the accumulate pass's sum over one sampler per AA sample of a batch.
"""

from dataclasses import dataclass, replace

from . import models
from .blocks import KIND_CODES
from .limits import (
    LIGHT_RECORD_TEXELS,
    LIGHT_TABLE_WIDTH,
    MASK_LIGHTS_MAX,
    STATIC_LIGHTS_MAX,
    SURFACE_SAMPLER_COAT_NORMAL_MAP,
    SURFACE_SAMPLER_FIRST_MASK,
    SURFACE_SAMPLER_GGX_E,
    SURFACE_SAMPLER_LIGHT_TABLE,
    SURFACE_SAMPLER_METAL_ALBEDO,
    SURFACE_SAMPLER_NORMAL_MAP,
    SURFACE_SAMPLER_S_IOR,
    SURFACE_SAMPLER_SHADOW_ATLAS,
    SURFACE_SAMPLER_WORLD_IRRADIANCE,
    SURFACE_SAMPLER_WORLD_SPECULAR,
    VERTEX_HALF_MAX,
)
from .material_ir import (
    PRINCIPLED_GRAPH_INPUTS,
    extra_uv_maps,
    images,
    uses_generated,
    uses_geometry,
    uses_object_position,
    uses_vertex_color,
)
from .shader_sources import light_index_function
from .surface.material_codegen import (
    fragment_function,
    height_function,
    takes_implicit_derivatives,
    texture_sampler,
)

# The kinds a light loop compiles only where the frame has them (shading.glsl LIGHT_IS_*).
LOOPED_KIND_DEFINES = {
    KIND_CODES["SPOT"]: "LUCENT_LIGHTS_SPOT",
    KIND_CODES["AREA"]: "LUCENT_LIGHTS_AREA",
}

# The shaders/ files the per-pixel surface shader builds on (the probe tests compile these).
SURFACE_FRAGMENT_LIBRARY = (
    "common/guards.glsl",
    "common/hash.glsl",
    "lighting/lights_data.glsl",
    "lighting/lights.glsl",
    "lighting/area_lights.glsl",
    "lighting/diffuse.glsl",
    "common/texture_sampling.glsl",
)
# What a material graph needs alone (a depth or caster shader that reads an alpha graph).
GRAPH_LIBRARY = (
    "common/guards.glsl",
    "common/hash.glsl",
    "common/texture_sampling.glsl",
    "surface/nodes.glsl",
)
SHADOW_FILTERS = ("NONE", "PCF", "POISSON", "PCSS")
# A linked Principled input (material_ir.PRINCIPLED_GRAPH_INPUTS) compiles in the lobe it
# may turn on per pixel.
_LOBES_OF_GRAPHS = {
    "COAT": {"coat_weight"},
    "SHEEN": {"sheen_weight"},
    "ANISOTROPIC": {"anisotropic", "anisotropic_rotation"},
    "ROUGH_DIFFUSE": {"diffuse_roughness"},
    "SPECULAR": {"ior", "specular_ior_level"},
}
# Linked Principled inputs that read Cycles' whole tables per pixel (as a Roughness graph).
_TABLE_GRAPHS = {"ior", "specular_ior_level", "coat_roughness", "coat_ior"}
ALPHA_MODES = (None, "HASHED", "BLENDED")
# The Tangent node's directions Lucent draws, in LUCENT_ANISOTROPIC_TANGENT's order.
ANISOTROPIC_TANGENTS = ("RADIAL_Z", "RADIAL_X", "RADIAL_Y", "UV_MAP")


@dataclass(frozen=True)
class SurfaceVariant:
    holdout: bool = False  # no lighting: zero colour (holdouts, depth-only draws)
    camera_depth: bool = False  # writes camera depth (the Z pass) instead of colour
    # Writes the outlines' geometry (view normal and depth, the object) instead of colour.
    geometry_buffer: bool = False
    # Writes the data passes (core/passes.py: world normal and position, the Pass Indices).
    data_buffer: bool = False
    # Writes the Cryptomatte ids (core/cryptomatte.py: the object's, material's and asset's).
    crypto_buffer: bool = False
    # Also writes these material passes beside its colour (core/passes.py MATERIAL_PASS_ORDER).
    material_passes: tuple = ()
    # Also writes the frame's shader AOVs (core/aovs.py): per AOV (is colour, the graph
    # the material writes to it or None: 0), after its colour and material passes.
    aovs: tuple = ()
    # Also writes light groups' passes right after its colour (core/light_groups.py
    # LightGroupOutputs; None: none), at every AA sample.
    light_groups: object = None
    cel_bands: int = 0  # NPR: each light's diffuse response in this many tones (0: smooth)
    diffuse: str = "LAMBERT"
    specular: str = "NONE"
    shading: str = "PER_PIXEL"
    options: frozenset = frozenset()  # the specular model's boolean options that are on
    base_color_graph: object = None  # material_ir expression (None: the block's base colour)
    emission_graph: object = None  # material_ir expression of the Principled Emission Color
    roughness_graph: object = None  # Principled Roughness and Metallic from the node graph
    metallic_graph: object = None
    input_graphs: tuple = ()  # ((name, graph), ...): other Principled inputs, per pixel
    normal_map: bool = False  # a Normal Map node perturbs N
    normal_map_space: str = "TANGENT"  # its space (reference/normal_map.py NORMAL_MAP_FLIP)
    # Thesis 7.1.3: the first VERTEX_HALF_MAX lights' and the view's directions in tangent
    # space per vertex, interpolated (a tangent-space normal map only).
    normal_map_vertex_space: bool = False
    # The Principled coat's normal (scene_data.COAT_NORMALS) and, for a MAP, its space.
    coat_normal: str = "SMOOTH"
    coat_normal_space: str = "TANGENT"
    specular_normal_correction: bool = False  # Cycles' Bump Map Correction (Principled)
    # The anisotropic lobes' tangent: a Tangent node's ANISOTROPIC_TANGENTS entry ("RADIAL_Z",
    # Cycles' default, or RADIAL_X / RADIAL_Y, or UV_MAP: the mesh's MikkTSpace tangent).
    anisotropic_tangent: str = "RADIAL_Z"
    bump_graph: object = None  # a Bump node's Height graph perturbs N
    # its (Strength, signed Distance, Filter Width[, object space]), compiled in
    bump: tuple = (1.0, 1.0, 1.0)
    # The bump height's (lowest, highest) offset in world units and how the relief is drawn
    # (a surface.parallax_options.ParallaxOptions) where it is parallax-mapped
    # (shaders/surface/parallax.glsl); (): the surface as it is.
    parallax: tuple = ()
    shadow_filter: str | None = None  # None: no shadow maps
    pcf_radius: int = 0
    mask_lights: tuple = ()  # light index of each screen-space shadow mask, in sampler order
    # The lights' shadows read from the frame's pixel-centre visibility: each light's slot in
    # it (-1: casts none), () where the maps are read here (shadow_filter is None with it:
    # core/shadows/visibility_plan.py).
    shadow_once: tuple = ()
    world_occlusion: int = -1  # mask sampler slot of the world light's visibility (-1: none)
    # A thesis-model surface's environment mapping (models.ENVIRONMENT_MAPPINGS), read from
    # the world's maps: it needs a world (with_world drops it otherwise).
    environment_mapping: str = "NONE"
    light_kinds: tuple | None = None  # unrolled light list: each light's kind code
    # Not unrolled: the kind codes the frame has (the loop compiles the others out).
    looped_kinds: tuple = ()
    # The frame's lights in the light table, culled by its grid (core/light_table.py), not in
    # the light block: a frame past UNIFORM_LIGHTS_MAX lights.
    light_table: bool = False
    # Many instances in one draw, each one's matrices from the InstanceBlock (gl_InstanceID)
    # rather than the draw's push constants (core/surface/instancing.py).
    instanced: bool = False
    principled: tuple | None = None  # Cycles' Principled BSDF with these lobes, not the models
    # Directions per light its glossy lobes integrate over the light's disc (0: its centre).
    light_disc_samples: int = 0
    # Principled Alpha < 1 somewhere: "HASHED" (Dithered: fragments dropped per AA sample) or
    # "BLENDED" (drawn after the opaque surfaces, back to front, blended); the alpha graph is
    # a scalar material_ir expression (a Const for an unlinked Alpha). None: opaque.
    alpha: str | None = None
    alpha_graph: object = None
    # A Mix or Add Shader of two BSDFs: the second one's variant (its closure stack and
    # graphs) and the two shaders' weights (scalar material_ir graphs).
    second: "SurfaceVariant | None" = None
    mix_weights: tuple = ()
    # How the world lights the surface (core/world/world_plan.py): NONE (black), CONSTANT
    # (the light block's radiance) or MAP (the world-light pass's maps).
    world: str = "NONE"
    world_lobe_samples: int = 0  # MAP: directions per glossy lobe (0: the split sum)

    def __post_init__(self):
        if len(self.mask_lights) > MASK_LIGHTS_MAX:
            raise ValueError(f"{len(self.mask_lights)} mask lights, at most {MASK_LIGHTS_MAX}")
        masks = len(self.mask_lights) + int(self.world_occlusion >= 0)
        if self.light_table and masks >= MASK_LIGHTS_MAX:
            raise ValueError(f"{masks} screen masks and the light table, at most {MASK_LIGHTS_MAX}")
        if self.light_kinds is not None and len(self.light_kinds) > STATIC_LIGHTS_MAX:
            raise ValueError(
                f"{len(self.light_kinds)} unrolled lights, at most {STATIC_LIGHTS_MAX}"
            )
        if self.shadow_filter is not None and self.shadow_filter not in SHADOW_FILTERS:
            raise ValueError(f"unknown shadow filter {self.shadow_filter!r}")
        if (self.alpha is None) != (self.alpha_graph is None) or self.alpha not in ALPHA_MODES:
            raise ValueError(f"alpha {self.alpha!r} needs an alpha graph (and only it)")

    # -- construction ---------------------------------------------------------------------

    @classmethod
    def for_material(cls, material) -> "SurfaceVariant":
        """Exactly the models and inputs `material` (a MaterialData) uses."""
        variant = cls._models_of(material)
        return replace(variant, cel_bands=material.cel_bands) if material.cel_bands else variant

    @classmethod
    def _models_of(cls, material) -> "SurfaceVariant":
        alpha = {
            "alpha": material.alpha_mode if material.alpha_graph is not None else None,
            "alpha_graph": material.alpha_graph,
        }
        bump = {"bump_graph": material.bump_graph}
        if material.bump_graph is not None:
            bump["bump"] = tuple(material.bump)
            if material.parallax:
                from .surface.parallax_options import ParallaxOptions

                options = material.parallax_options or ParallaxOptions()
                bump["parallax"] = (*material.parallax, options)
        if material.principled is not None:
            from ..reference.principled import principled_lobes

            mix = {}
            if material.second is not None:
                second = replace(cls.for_material(material.second), normal_map=False)
                mix = {"second": second, "mix_weights": tuple(material.mix_weights)}
            lobes = principled_lobes(material.principled)
            if material.metallic_graph is not None and "METAL" not in lobes:
                lobes = tuple(sorted((*lobes, "METAL")))
            linked = {name for name, _g in material.input_graphs}
            for lobe, names in _LOBES_OF_GRAPHS.items():
                if linked & names and lobe not in lobes:
                    lobes = tuple(sorted((*lobes, lobe)))
            return cls(
                principled=lobes,
                base_color_graph=material.base_color_graph,
                emission_graph=material.emission_graph,
                roughness_graph=material.roughness_graph,
                metallic_graph=material.metallic_graph,
                input_graphs=material.input_graphs,
                normal_map=material.normal_texture is not None,
                normal_map_space=material.normal_space,
                normal_map_vertex_space=_vertex_space(material),
                coat_normal=material.coat_normal if "COAT" in lobes else "SMOOTH",
                coat_normal_space=material.coat_normal_space,
                specular_normal_correction=material.bump_map_correction,
                anisotropic_tangent=material.anisotropic_tangent,
                **bump,
                **alpha,
                **mix,
            )
        return cls(
            diffuse=material.diffuse_model,
            specular=material.specular_model,
            shading=material.shading_method,
            options=models.active_options(material),
            base_color_graph=material.base_color_graph,
            normal_map=material.normal_texture is not None,
            normal_map_space=material.normal_space,
            normal_map_vertex_space=_vertex_space(material),
            # Per pixel only: Gouraud and flat shading have no pixel normal to reflect about.
            environment_mapping=material.environment_mapping
            if models.SHADING_METHODS[material.shading_method].per_pixel_normal
            else "NONE",
            **bump,
            **alpha,
        )

    def for_depth(
        self, base: "SurfaceVariant", *, blended_hashed: bool = False
    ) -> "SurfaceVariant | None":
        """The depth-only variant `base` (DEPTH_ONLY, CAMERA_DEPTH) for this surface: with its
        alpha where it is hashed, so the depth passes drop what its colour pass drops; None
        where it writes no depth (blended, as EEVEE's blended surfaces), or with
        `blended_hashed` its alpha dithered as a hashed one's (Cryptomatte's coverage: its
        alpha's share of the samples, as Cycles gives a transparent surface). A hashed alpha
        that reads the normal or view (Fresnel, Layer Weight) is written whole: the depth
        shader has no view."""
        if self.alpha == "BLENDED":
            if not blended_hashed or self.alpha_graph is None or uses_geometry(self.alpha_graph):
                return None
            return replace(base, alpha="HASHED", alpha_graph=self.alpha_graph)
        if self.alpha == "HASHED" and not uses_geometry(self.alpha_graph):
            return replace(base, alpha=self.alpha, alpha_graph=self.alpha_graph)
        return base

    def with_shadows(self, shadow_filter, pcf_radius, mask_lights, once=()) -> "SurfaceVariant":
        """Shadowed by the maps with `shadow_filter` (None: none) and the screen masks of
        `mask_lights`; `once` (each light's slot of the frame's pixel-centre visibility, or
        ()): the maps read once at each pixel's centre where this surface is the one a centre
        sees alike at every sample (opaque: not blended, nor dithered, whose samples see
        other surfaces than their centre does; per pixel; not displaced by parallax mapping:
        core/shadows/visibility_plan.py), else at every sample."""
        if self.holdout:
            return self
        if (
            once
            and shadow_filter is not None
            and self.alpha is None
            and self.shading == "PER_PIXEL"
            and not self.parallax_mapped
        ):
            return replace(self, shadow_once=tuple(once), mask_lights=tuple(mask_lights))
        return replace(
            self,
            shadow_filter=shadow_filter,
            pcf_radius=int(pcf_radius) if shadow_filter == "PCF" else 0,
            mask_lights=tuple(mask_lights),
        )

    def with_lights(self, light_kinds, disc_samples=0, table=False) -> "SurfaceVariant":
        """Lights unrolled (kind codes in light-block order), except for a holdout, with no
        lights (the shader would drop normal_matrix, which every draw sets), too many or
        the light `table`'s (read from it, in a loop); a Principled surface's glossy lobes
        over `disc_samples` directions of each light's disc where the frame has a light
        with a size (2 or more)."""
        if self.holdout:
            return self
        variant = replace(self, light_table=True) if table else self
        # The per-vertex light-space normal map keeps the thesis's one direction per light.
        if self.principled is not None and disc_samples >= 2 and not self.normal_map_vertex_space:
            variant = replace(variant, light_disc_samples=int(disc_samples))
        # Unrolled, each light would inline the quadrature's lobes: measured 12 times the
        # compile time on llvmpipe (113 s against 9 s on a glTF lamp of 6 lights).
        if (
            table
            or variant.light_disc_samples >= 2
            or not 0 < len(light_kinds) <= STATIC_LIGHTS_MAX
        ):
            return replace(variant, looped_kinds=tuple(sorted(set(light_kinds))))
        return replace(variant, light_kinds=tuple(light_kinds))

    def with_world(
        self, world: str, lobe_samples: int = 0, occlusion: int = -1
    ) -> "SurfaceVariant":
        """Lit by the world as the frame has it (a holdout is not lit); a MAP world's glossy
        lobes over `lobe_samples` directions each (0: the split sum); its light occluded by
        the screen-space visibility in mask sampler slot `occlusion` (-1: not occluded)."""
        if self.holdout:
            return self
        samples = int(lobe_samples) if world == "MAP" and self.principled is not None else 0
        occluded = int(occlusion) if world != "NONE" else -1
        environment = self.environment_mapping if world != "NONE" else "NONE"
        return replace(
            self,
            world=world,
            world_lobe_samples=samples,
            world_occlusion=occluded,
            environment_mapping=environment,
        )

    # -- what the shader is made of -------------------------------------------------------

    @property
    def shader_name(self) -> str:
        """How errors name this shader."""
        if self.holdout:
            return "surface depth"
        if self.principled is not None:
            return f"surface (Principled {', '.join(self.principled) or 'diffuse'})"
        return f"surface ({self.diffuse}, {self.specular})"

    @property
    def method(self) -> models.ShadingMethod:
        return models.SHADING_METHODS[self.shading]

    @property
    def graphs(self) -> tuple:
        """Every graph the shader evaluates (a mixed second shader's and the weights too)."""
        return (
            *self.closure_graphs,
            self.alpha_graph,
            self.bump_graph,
            *self.mix_weights,
            *(self.second.closure_graphs if self.second is not None else ()),
            *(graph for _is_color, graph in self.aovs),
        )

    @property
    def closure_graphs(self) -> tuple:
        """The graphs of this shader's closure stack."""
        return (
            self.base_color_graph,
            self.emission_graph,
            self.roughness_graph,
            self.metallic_graph,
            *(graph for _name, graph in self.input_graphs),
        )

    @property
    def closures(self) -> tuple:
        """The variants whose Principled closure stacks the shader draws (one, or two mixed)."""
        return (self,) if self.second is None else (self, self.second)

    @property
    def texture_count(self) -> int:
        slots = [i.slot for g in self.graphs if g is not None for i in images(g)]
        return max(slots) + 1 if slots else 0

    @property
    def parallax_mapped(self) -> bool:
        """The relief is drawn by parallax occlusion mapping (a colour pass's surface only)."""
        return bool(self.parallax) and self.bump_graph is not None and not self.holdout

    @property
    def parallax_early_exit(self) -> bool:
        """The relief's marches may stop early (parallax.glsl): no image lookup of its height
        takes implicit derivatives (those need the quad's fragments in step). Lookups of the
        mesh's uv, or an affine map of it, take explicit ones; Closest and Cubic take none."""
        return self.parallax_mapped and not any(
            takes_implicit_derivatives(i) for i in images(self.bump_graph)
        )

    @property
    def writes_parallax_depth(self) -> bool:
        """The relief's displaced point gives the fragment's depth (POM and parallax; emboss
        leaves the surface where it is)."""
        return self.parallax_mapped and self.parallax[2].mode != "EMBOSS"

    def parallax_prelude(self) -> str:
        """Before every source of a parallax-mapped variant: the mesh's uv (and object
        position) varyings renamed, and in the fragment stage `v_uv` / `v_object_position`
        the displaced point's (the mesh's plus parallax_displace's offsets), so that every
        graph reads the relief where the view ray meets it."""
        if not self.parallax_mapped:
            return ""
        names = {"uv": "vec2"} | ({"object_position": "vec3"} if self.object_position else {})
        fragment = "".join(
            f"{t} lucent_parallax_{n} = {t}(0.0);\n#define v_{n} (v_{n}_mesh + lucent_parallax_{n})\n"
            for n, t in names.items()
        )
        # The mesh's uv per pixel: the graphs' image lookups take it as their gradient.
        fragment += "vec2 parallax_duv_dx, parallax_duv_dy;\n"
        vertex = "".join(f"#define v_{n} v_{n}_mesh\n" for n in names)
        return f"#ifdef GPU_FRAGMENT_SHADER\n{fragment}#else\n{vertex}#endif\n"

    @property
    def object_position(self) -> bool:
        """A graph reads the object-space position (the vertex stage passes it on)."""
        return any(g is not None and uses_object_position(g) for g in self.graphs)

    @property
    def vertex_color(self) -> bool:
        """A graph reads the mesh's colour attribute (a vertex input, passed on)."""
        return any(g is not None and uses_vertex_color(g) for g in self.graphs)

    @property
    def generated(self) -> bool:
        """A graph reads the Generated texture coordinate (a vertex input, passed on), or the
        anisotropic lobes turn about the default tangent made from it."""
        if self.anisotropic:
            return True
        return any(g is not None and uses_generated(g) for g in self.graphs)

    @property
    def per_pixel_tables(self) -> bool:
        """A graph sets the roughness or an IOR: the shader reads Cycles' whole tables."""
        linked = {name for c in self.closures for name, _g in c.input_graphs}
        roughness = any(c.roughness_graph is not None for c in self.closures)
        return roughness or bool(linked & _TABLE_GRAPHS)

    @property
    def tangent_space_normal_map(self) -> bool:
        """The normal map reads the mesh's MikkTSpace tangents (a vertex input)."""
        return self.normal_map and self.normal_map_space == "TANGENT"

    @property
    def anisotropic(self) -> bool:
        return any(
            c.principled is not None and "ANISOTROPIC" in c.principled for c in self.closures
        )

    @property
    def tangent_attribute(self) -> bool:
        """The mesh's MikkTSpace tangents are a vertex input (a tangent-space normal map, or
        the anisotropic lobes along a UV map's tangent)."""
        uv_tangent = self.anisotropic and self.anisotropic_tangent == "UV_MAP"
        return self.tangent_space_normal_map or (
            (uv_tangent or self.tangent_space_coat_normal_map) and not self.holdout
        )

    @property
    def tangent_space_coat_normal_map(self) -> bool:
        return self.coat_normal == "MAP" and self.coat_normal_space == "TANGENT"

    @property
    def extra_uv_maps(self) -> int:
        """How many of the material's other UV maps the graphs read (vertex inputs uv_k)."""
        return max([0, *(extra_uv_maps(g) for g in self.graphs if g is not None)])

    @property
    def metal_albedo_table(self) -> bool:
        """Reads the F82 metal's albedo table: for the world's glossy light or the Glossy
        Color pass (principled_material.glsl)."""
        if self.principled is None or self.holdout:
            return False
        return self.world != "NONE" or self.glossy_color_pass

    @property
    def glossy_color_pass(self) -> bool:
        """Writes Glossy Color or Glossy Direct, which both need the glossy colour."""
        return bool({"glossy_color", "glossy_direct"} & set(self.material_passes))

    @property
    def shadowed(self) -> bool:
        return self.shadow_filter is not None

    @property
    def instanceable(self) -> bool:
        """Drawn the same for every instance but for its matrices, which only the vertex stage
        reads: not sorted per object (blended), no per-object hash or id, no bump or
        anisotropic tangent (their fragment stages read the matrices)."""
        per_object = (
            self.alpha is not None or self.geometry_buffer or self.data_buffer or self.crypto_buffer
        )
        fragment_matrices = self.bump_graph is not None or self.anisotropic
        second = self.second is None or self.second.instanceable
        return not (per_object or fragment_matrices) and second

    @property
    def vertex_half_vectors(self) -> bool:
        return self.specular == "BLINN_PHONG" and "per_vertex_half_vector" in self.options

    def defines(self) -> dict:
        alpha = {f"LUCENT_ALPHA_{self.alpha}": "1"} if self.alpha else {}
        if self.object_position:
            alpha["LUCENT_GRAPH_OBJECT_POSITION"] = "1"
        if self.vertex_color:
            alpha["LUCENT_GRAPH_VERTEX_COLOR"] = "1"
        if self.generated:
            alpha["LUCENT_GRAPH_GENERATED"] = "1"
        if self.extra_uv_maps:
            alpha["LUCENT_EXTRA_UV_MAPS"] = str(self.extra_uv_maps)
        if self.instanced:
            alpha["LUCENT_INSTANCED"] = "1"
        groups = self.light_groups.defines() if self.light_groups is not None else {}
        if self.holdout:
            return {
                "LUCENT_HOLDOUT": "1",
                **groups,
                **({"LUCENT_CAMERA_DEPTH": "1"} if self.camera_depth else {}),
                **({"LUCENT_GEOMETRY_BUFFER": "1"} if self.geometry_buffer else {}),
                **({"LUCENT_DATA_BUFFER": "1"} if self.data_buffer else {}),
                **({"LUCENT_CRYPTO_BUFFER": "1"} if self.crypto_buffer else {}),
                **alpha,
            }
        d = {f"LUCENT_SHADING_{self.shading}": "1", **alpha, **groups}
        if self.material_passes:
            d["LUCENT_MATERIAL_PASSES"] = "1"
            d.update({f"LUCENT_PASS_{key.upper()}": "1" for key in self.material_passes})
            if self.glossy_color_pass:
                d["LUCENT_GLOSSY_COLOR"] = "1"  # principled_layers estimates it
        if self.data_buffer:  # the data passes with the shading normal (surface_frag.glsl)
            d["LUCENT_DATA_SHADING_NORMAL"] = "1"
        if self.aovs:
            d["LUCENT_AOVS"] = "1"
        if self.cel_bands:
            d["LUCENT_CEL_BANDS"] = str(self.cel_bands)
        if self.principled is not None:
            d["LUCENT_PRINCIPLED"] = "1"
            if self.specular_normal_correction:
                d["LUCENT_SPECULAR_NORMAL_CORRECTION"] = "1"
            d.update({f"LUCENT_PRINCIPLED_{lobe}": "1" for lobe in self.principled})
        if self.base_color_graph is not None:
            d["LUCENT_BASE_COLOR_GRAPH"] = "1"
        if self.emission_graph is not None:
            d["LUCENT_EMISSION_GRAPH"] = "1"
        if self.roughness_graph is not None:
            d["LUCENT_ROUGHNESS_GRAPH"] = "1"
        if self.per_pixel_tables:
            d["LUCENT_PRINCIPLED_TABLES"] = "1"
        if any(g is not None and uses_geometry(g) for g in self.graphs):
            d["LUCENT_GRAPH_GEOMETRY"] = "1"
        if self.metallic_graph is not None:
            d["LUCENT_METALLIC_GRAPH"] = "1"
        for name, _graph in self.input_graphs:
            d[f"LUCENT_GRAPH_{name.upper()}"] = "1"
        if self.normal_map:
            d["LUCENT_NORMAL_MAP"] = "1"
            if self.normal_map_vertex_space:
                d["LUCENT_NORMAL_MAP_VERTEX_SPACE"] = "1"
            d.update(_normal_map_defines("LUCENT_NORMAL_MAP", self.normal_map_space))
        if self.coat_normal == "SHADING" and not self.holdout:
            d["LUCENT_COAT_NORMAL_SHADING"] = "1"
        elif self.coat_normal == "MAP" and not self.holdout:
            d["LUCENT_COAT_NORMAL_MAP"] = "1"
            d.update(_normal_map_defines("LUCENT_COAT_NORMAL_MAP", self.coat_normal_space))
        if self.bump_graph is not None:
            d["LUCENT_BUMP"] = "1"
        if self.parallax_mapped:
            low, high, options = self.parallax
            d["LUCENT_PARALLAX"] = "1"
            d.update(options.defines())
            if self.parallax_early_exit:
                d["LUCENT_PARALLAX_EARLY_EXIT"] = "1"
            d["LUCENT_PARALLAX_LOW"] = repr(float(low))
            d["LUCENT_PARALLAX_HIGH"] = repr(float(high))
        if self.vertex_half_vectors:
            d["LUCENT_VERTEX_HALF_VECTOR"] = "1"
        if self.shadow_once and not self.holdout:
            d["LUCENT_SHADOW_ONCE"] = "1"
        if self.shadowed:
            d["LUCENT_SHADOWS"] = "1"
            d[f"LUCENT_SHADOW_FILTER_{self.shadow_filter}"] = "1"
            if self.shadow_filter == "PCF":
                d["LUCENT_SHADOW_PCF_RADIUS"] = str(self.pcf_radius)
        if self.second is not None:
            from .surface.mixed_closure import second_closure_defines

            d["LUCENT_MIX_SHADER"] = "1"
            d.update(second_closure_defines(self.second.defines()))
        if self.anisotropic and not self.holdout:
            d["LUCENT_ANISOTROPIC_TANGENT"] = str(
                ANISOTROPIC_TANGENTS.index(self.anisotropic_tangent)
            )
        if self.tangent_attribute:
            d["LUCENT_TANGENT_ATTRIBUTE"] = "1"  # the vertex stage passes v_tangent on
        if self.light_disc_samples >= 2:
            d["LUCENT_LIGHT_DISC_SAMPLES"] = str(self.light_disc_samples)
        if self.world != "NONE" and not self.holdout:
            d[f"LUCENT_WORLD_{self.world}"] = "1"
            if self.world_lobe_samples > 0:
                d["LUCENT_WORLD_LOBE_SAMPLES"] = str(self.world_lobe_samples)
            if self.world_occlusion >= 0:
                d["LUCENT_WORLD_OCCLUSION"] = "1"
            if self.environment_mapping != "NONE":
                d[f"LUCENT_ENVIRONMENT_{self.environment_mapping}"] = "1"
        if self.light_table:
            d["LUCENT_LIGHT_TABLE"] = "1"
            d["LUCENT_LIGHT_TABLE_WIDTH"] = str(LIGHT_TABLE_WIDTH)
            d["LUCENT_LIGHT_RECORD_TEXELS"] = str(LIGHT_RECORD_TEXELS)
        for code in self.looped_kinds:
            kind = LOOPED_KIND_DEFINES.get(code)
            if kind is not None:
                d[kind] = "1"
        if self.light_kinds is not None:
            d["LUCENT_STATIC_LIGHTS"] = "1"
            d["LUCENT_LIGHT_LIST"] = " ".join(
                f"LUCENT_LIGHT({i}, {kind})" for i, kind in enumerate(self.light_kinds)
            )
        return d

    def library(self) -> list:
        """The shaders/ files before the generated code, in dependency order."""
        hashed = ["common/alpha_hash.glsl"] if self.alpha == "HASHED" else []
        if self.holdout:
            if self.alpha_graph is None:
                return ["common/guards.glsl"]
            return [*GRAPH_LIBRARY, *hashed]
        files = list(SURFACE_FRAGMENT_LIBRARY) + hashed
        if any(g is not None for g in self.graphs):
            files.append("surface/nodes.glsl")
        if self.normal_map or self.bump_graph is not None or self.coat_normal == "MAP":
            files.append("surface/normal_map.glsl")
        if self.specular != "NONE":
            files.append("lighting/specular.glsl")
        if self.principled is not None or self.world != "NONE":
            files.append("lighting/ggx_sampling.glsl")
        if self.principled is not None:
            files.append("lighting/principled.glsl")
            if any("SHEEN" in c.principled for c in self.closures):
                files.append("lighting/sheen.glsl")
        if self.world != "NONE":
            files.append("lighting/world_light.glsl")
        if self.world_occlusion >= 0:
            files.append("lighting/occlusion.glsl")
        if self.environment_mapping != "NONE":
            files.append("lighting/environment_bump.glsl")
        if self.shadowed:
            files += ["shadows/shadow_math.glsl", "shadows/shadows.glsl"]
        elif "shadow" in self.material_passes:  # the Shadow pass's value (no lookup)
            files.append("shadows/shadow_math.glsl")
        if self.cel_bands:
            files.append("lighting/cel.glsl")
        return files

    def after_generated(self) -> list:
        """The shaders/ files between generated_glsl and generated_after_glsl."""
        if self.holdout:
            return []
        material = ["lighting/principled_material.glsl"] if self.principled is not None else []
        parallax = ["surface/parallax.glsl"] if self.parallax_mapped else []
        return [*material, "lighting/area_light_sample.glsl", "lighting/shading.glsl", *parallax]

    def uniform_blocks(self) -> list:
        """(binding, struct, name)."""
        blocks = [(0, "FrameBlock", "frame_block")]
        if not self.holdout:
            blocks += [(1, "LightBlock", "light_block"), (2, "MaterialBlock", "material_block")]
        if self.shadowed:
            blocks.append((3, "ShadowBlock", "shadow_block"))
        if self.second is not None:
            blocks.append((4, "MaterialBlock", "material_b_block"))
        if self.instanced:
            blocks.append((5, "InstanceBlock", "instance_block"))
        return blocks

    def samplers(self) -> list:
        """(unit, type, name)."""
        out = []
        for slot in range(self.texture_count):
            out.append((slot, "FLOAT_2D", texture_sampler(slot)))
        if self.per_pixel_tables:
            out.append((SURFACE_SAMPLER_GGX_E, "FLOAT_2D", "principled_ggx_e"))
            out.append((SURFACE_SAMPLER_S_IOR, "FLOAT_2D", "principled_s_ior"))
        if self.normal_map:
            out.append((SURFACE_SAMPLER_NORMAL_MAP, "FLOAT_2D", "normal_texture"))
        if self.coat_normal == "MAP" and not self.holdout:
            out.append((SURFACE_SAMPLER_COAT_NORMAL_MAP, "FLOAT_2D", "coat_normal_texture"))
        if self.world == "MAP" and not self.holdout:
            out.append((SURFACE_SAMPLER_WORLD_IRRADIANCE, "FLOAT_2D", "world_irradiance_map"))
            out.append((SURFACE_SAMPLER_WORLD_SPECULAR, "FLOAT_2D", "world_specular"))
        if self.metal_albedo_table:
            out.append((SURFACE_SAMPLER_METAL_ALBEDO, "FLOAT_2D", "principled_metal_st"))
        if self.shadowed:
            out.append((SURFACE_SAMPLER_SHADOW_ATLAS, "FLOAT_2D_ARRAY", "shadow_atlas"))
        elif self.shadow_once and not self.holdout:  # the atlas's unit: no map is read here
            out.append((SURFACE_SAMPLER_SHADOW_ATLAS, "FLOAT_2D_ARRAY", "shadow_visibility"))
        for slot in range(len(self.mask_lights)):
            out.append((SURFACE_SAMPLER_FIRST_MASK + slot, "FLOAT_2D", mask_sampler(slot)))
        if self.world_occlusion >= 0:
            slot = SURFACE_SAMPLER_FIRST_MASK + self.world_occlusion
            out.append((slot, "FLOAT_2D", "world_occlusion"))
        if self.light_table and not self.holdout:
            out.append((SURFACE_SAMPLER_LIGHT_TABLE, "FLOAT_2D", "light_table"))
        return out

    def varyings(self) -> list:
        """(interpolation, type, name) from the vertex to the fragment stage."""
        out = [("smooth", "VEC3", "v_world_position"), ("smooth", "VEC3", "v_normal")]
        mesh = "_mesh" if self.parallax_mapped else ""  # parallax_prelude's names
        out.append(("smooth", "VEC2", f"v_uv{mesh}"))
        if self.camera_depth or self.geometry_buffer:
            out.append(("smooth", "FLOAT", "v_depth"))
        if self.object_position:
            out.append(("smooth", "VEC3", f"v_object_position{mesh}"))
        if self.vertex_color:
            out.append(("smooth", "VEC4", "v_color"))
        if self.generated:
            out.append(("smooth", "VEC3", "v_generated"))
        out += [("smooth", "VEC2", f"v_uv_{k}") for k in range(1, self.extra_uv_maps + 1)]
        if self.tangent_attribute:
            out.append(("smooth", "VEC4", "v_tangent"))
        if self.normal_map_vertex_space and not self.holdout:
            out.append(("smooth", "VEC3", "v_view_tangent"))
            out += [("smooth", "VEC3", f"v_light_tangent_{i}") for i in range(VERTEX_HALF_MAX)]
        method = self.method
        if not self.holdout and method.vertex_diffuse:
            interpolation = "flat" if method.flat else "smooth"
            out.append((interpolation, "VEC3", "v_diffuse_light"))
            if method.vertex_specular:
                out.append((interpolation, "VEC3", "v_specular_light"))
        if self.vertex_half_vectors:
            out += [("smooth", "VEC3", f"v_half_{i}") for i in range(VERTEX_HALF_MAX)]
        return out

    def vertex_inputs(self) -> list:
        inputs = [("VEC3", "position"), ("VEC3", "normal"), ("VEC2", "uv")]
        if self.shading == "FLAT" and not self.holdout:
            inputs.append(("VEC3", "face_normal"))
        if self.tangent_attribute and not self.holdout:
            inputs.append(("VEC4", "tangent"))
        if self.vertex_color:
            inputs.append(("VEC4", "color"))
        if self.generated:
            inputs.append(("VEC3", "generated"))
        inputs += [("VEC2", f"uv_{k}") for k in range(1, self.extra_uv_maps + 1)]
        return inputs

    def fragment_outputs(self) -> list:
        if self.geometry_buffer:
            return [("VEC4", "out_geometry")]
        if self.data_buffer:
            outputs = [
                ("VEC4", "out_normal"),
                ("VEC4", "out_position"),
                ("VEC4", "out_environment"),
            ]
            # A surface's own data variant (surface/draws.py data_draws) still shades its
            # colour, into no target: it declares it.
            return outputs if self.holdout else [*outputs, ("VEC4", "out_color")]
        if self.crypto_buffer:
            return [("VEC4", "out_crypto_ids")]
        if self.camera_depth:
            return [("FLOAT", "out_depth")]
        # The light groups right after the colour: the samples after the first attach them
        # alone (the first sample's material passes and AOVs follow them).
        groups = self.light_groups.count if self.light_groups is not None else 0
        outputs = [("VEC4", "out_color")] + [("VEC4", f"out_group_{k}") for k in range(groups)]
        if self.holdout:
            return outputs
        outputs += [("VEC4", f"out_{key}") for key in self.material_passes]
        return outputs + [("VEC4", f"out_aov_{k}") for k in range(len(self.aovs))]

    def _alpha_glsl(self) -> str:
        if self.alpha_graph is None:
            return ""
        return fragment_function("float", "material_alpha", self.alpha_graph)

    def _extra_uvs_glsl(self) -> str:
        if not self.extra_uv_maps:
            return ""
        lines = "".join(f"  v_uv_{k} = uv_{k};\n" for k in range(1, self.extra_uv_maps + 1))
        return f"#ifdef GPU_VERTEX_SHADER\nvoid write_extra_uvs()\n{{\n{lines}}}\n#endif\n"

    def generated_glsl(self) -> str:
        groups = self.light_groups.glsl() if self.light_groups is not None else ""
        if self.holdout:  # its zeros into the light groups too
            return self._extra_uvs_glsl() + groups + self._alpha_glsl()
        diffuse = models.DIFFUSE_MODELS[self.diffuse]
        specular = models.SPECULAR_MODELS[self.specular]
        parts = [
            self._extra_uvs_glsl(),
            groups,
            # shadow_slot_of(i): light i's slot of the pixel-centre visibility (shading.glsl
            # shadow_factor; -1: it casts no shadow).
            light_index_function("shadow_slot_of", self.shadow_once, -1)
            if self.shadow_once
            else "",
            "/* Per unit albedo: BRDF * cos, see diffuse.glsl. */\n"
            "float material_diffuse(vec3 N, vec3 L, vec3 V)\n{\n"
            f"  return {diffuse.glsl(self.options)};\n}}\n",
        ]
        if self.specular == "BLINN_PHONG":
            parts.append(_half_vector_lookup(self.vertex_half_vectors))
        parts.append(
            "/* Per unit specular weight and colour: see specular.glsl. */\n"
            "float material_specular(vec3 N, vec3 L, vec3 V, vec3 T, vec3 B, int i)\n{\n"
            "  float n = material_block.weights.z;\n"
            f"  return {specular.glsl(self.options)};\n}}\n"
        )
        tangent = diffuse.tangent_frame or specular.tangent_frame
        parts.append(
            "/* The tangent frame only anisotropic models read (specular.glsl). */\n"
            "void material_tangent_frame(vec3 N, out vec3 T, out vec3 B)\n{\n"
            + (
                "  anisotropy_frame(N, mat3(model_matrix) * "
                "material_block.anisotropy_direction.xyz, T, B);\n"
                if tangent
                else "  T = vec3(0.0);\n  B = vec3(0.0);\n"
            )
            + "}\n"
        )
        parts.append(_screen_mask_factor(self.mask_lights))
        parts.append(_brdf_light(self.normal_map_vertex_space))
        if any(g is not None and uses_geometry(g) for g in self.graphs):
            # What Fresnel and Layer Weight read, set by the fragment stage before the graphs.
            parts.append("vec3 graph_N;\nvec3 graph_V;\nbool graph_backfacing;\n")
        parts += self._closure_functions("material_")
        if self.aovs:
            parts.append(_aovs_glsl(self.aovs))
        if self.per_pixel_tables:
            parts.append(_eavg_function())
        if self.second is not None:
            from .surface.mixed_closure import second_closure_glsl

            weight_a, weight_b = self.mix_weights
            parts.append("float mix_weight_a;\nfloat mix_weight_b;\n")  # set per pixel
            parts.append(fragment_function("float", "material_mix_weight_a", weight_a))
            parts.append(fragment_function("float", "material_mix_weight_b", weight_b))
            parts += self.second._closure_functions("material_b_")
            parts.append(second_closure_glsl())
        parts.append(self._alpha_glsl())
        if self.bump_graph is not None:
            parts.append(_bump_glsl(self.bump_graph, self.bump))
        return "".join(parts)

    def _closure_functions(self, prefix) -> list:
        """The closure stack's graph functions, named `prefix` + input."""
        functions = (
            ("vec3", "base_color", self.base_color_graph),
            ("vec3", "emission_color", self.emission_graph),
            ("float", "roughness", self.roughness_graph),
            ("float", "metallic", self.metallic_graph),
            *((PRINCIPLED_GRAPH_INPUTS[n], n, g) for n, g in self.input_graphs),
        )
        return [
            fragment_function(glsl_type, prefix + name, graph)
            for glsl_type, name, graph in functions
            if graph is not None
        ]

    def generated_after_glsl(self) -> str:
        """Generated code that needs shading.glsl (placed after it)."""
        parts = []
        if self.vertex_half_vectors:
            parts.append(_write_vertex_half_vectors())
        if self.normal_map_vertex_space and not self.holdout:
            parts.append(_write_tangent_space_lights())
        return "".join(parts)


def _aovs_glsl(aovs) -> str:
    """`write_aovs()`: each AOV's graph (a colour, alpha 1; a value in x) or 0 where the
    material writes none (surface_frag.glsl, core/aovs.py)."""
    parts, writes = [], []
    for k, (is_color, graph) in enumerate(aovs):
        if graph is None:
            writes.append(f"  out_aov_{k} = vec4(0.0);\n")
            continue
        parts.append(fragment_function("vec3" if is_color else "float", f"material_aov_{k}", graph))
        value = f"vec4(material_aov_{k}(), 1.0)" if is_color else f"vec4(material_aov_{k}())"
        writes.append(f"  out_aov_{k} = {value};\n")
    body = "".join(writes)
    return "".join(parts) + f"#ifdef GPU_FRAGMENT_SHADER\nvoid write_aovs()\n{{\n{body}}}\n#endif\n"


DEPTH_ONLY = SurfaceVariant(holdout=True)  # depth for shadow volumes and planar receivers
CAMERA_DEPTH = SurfaceVariant(holdout=True, camera_depth=True)  # the Z pass
GEOMETRY_BUFFER = SurfaceVariant(holdout=True, geometry_buffer=True)  # the outlines' input
DATA_BUFFER = SurfaceVariant(holdout=True, data_buffer=True)  # the data passes' input
CRYPTO_BUFFER = SurfaceVariant(holdout=True, crypto_buffer=True)  # the Cryptomatte ids


def mask_sampler(slot: int) -> str:
    return f"shadow_mask_{slot}"


def _half_vector_lookup(interpolated: bool) -> str:
    """Light i's half vector: interpolated from the vertices for the first VERTEX_HALF_MAX
    lights where the material asks for the thesis's cheaper per-vertex H (6.6.2)."""
    body = ""
    if interpolated:
        body = "#ifdef GPU_FRAGMENT_SHADER\n" + "".join(
            f"  if (i == {k}) {{\n    return v_half_{k};\n  }}\n" for k in range(VERTEX_HALF_MAX)
        )
        body += "#endif\n"
    return f"vec3 light_half_vector(vec3 L, vec3 V, int i)\n{{\n{body}  return half_vector(L, V);\n}}\n"


def _normal_map_defines(prefix, space) -> dict:
    """A Normal Map node's `{prefix}_MAPPED(color, strength)`: its normal on the side the
    camera sees (normal_map.glsl), in tangent space from the mesh's tangents, else from the
    colour flipped for the space through the matrix to world space."""
    if space == "TANGENT":
        return {f"{prefix}_MAPPED(color, strength)": "normal_map_tangent_front(color, strength)"}
    from ..reference.normal_map import NORMAL_MAP_FLIP, OBJECT_SPACES

    flip = "vec3({}, {}, {})".format(*NORMAL_MAP_FLIP[space])
    to_world = "normal_matrix" if space in OBJECT_SPACES else "mat3(1.0)"
    return {
        f"{prefix}_MAPPED(color, strength)": (
            f"normal_map_object(geometry_N, {to_world}, {flip}, color, strength, !gl_FrontFacing)"
        )
    }


def _vertex_space(material) -> bool:
    return (
        material.normal_texture is not None
        and material.normal_space == "TANGENT"
        and material.normal_map_method == "VERTEX_LIGHT_SPACE"
    )


def _brdf_light(vertex_space: bool) -> str:
    """The direction light i reaches the BRDF from: its own, or (thesis 7.1.3) its direction
    in tangent space interpolated from the vertices, back through this pixel's frame."""
    body = ""
    if vertex_space:
        body = "#ifdef GPU_FRAGMENT_SHADER\n" + "".join(
            f"  if (i == {k}) {{\n    return tangent_to_world * normalize(v_light_tangent_{k});\n  }}\n"
            for k in range(VERTEX_HALF_MAX)
        )
        body += "#endif\n"
    frame = "mat3 tangent_to_world; /* set by the fragment stage */\n" if vertex_space else ""
    return f"{frame}vec3 brdf_light(int i, vec3 L)\n{{\n{body}  return L;\n}}\n"


def _per_light_vertex_function(comment, signature, first_line, assignment) -> str:
    """A vertex-stage function writing one varying per light up to VERTEX_HALF_MAX (lights
    past the block's count get a default): `assignment` formatted with k."""
    lines = "".join(assignment.format(k=k) for k in range(VERTEX_HALF_MAX))
    return (
        f"#ifdef GPU_VERTEX_SHADER\n{comment}void {signature}\n{{\n"
        "  int count = int(light_block.ambient_count.w);\n"
        f"{first_line}{lines}}}\n#endif\n"
    )


def _write_tangent_space_lights() -> str:
    return _per_light_vertex_function(
        "/* Thesis 7.1.3: the view and the first lights' directions in the vertex's tangent\n"
        " * frame (rows T, B, N), interpolated; per pixel they go back through that pixel's. */\n",
        "write_tangent_space_lights(vec3 P, vec3 V, mat3 to_tangent)",
        "  v_view_tangent = to_tangent * V;\n",
        "  v_light_tangent_{k} = (count > {k}) ? to_tangent * light_direction({k}, P) : "
        "vec3(0.0, 0.0, 1.0);\n",
    )


def _write_vertex_half_vectors() -> str:
    return _per_light_vertex_function(
        "/* Thesis 6.6.2: H per vertex, interpolated (normalised again per pixel). */\n",
        "write_vertex_half_vectors(vec3 P, vec3 V)",
        "",
        "  v_half_{k} = (count > {k}) ? half_vector(light_direction({k}, P), V) : vec3(0.0);\n",
    )


def _screen_mask_factor(mask_lights) -> str:
    """Fraction of light i reaching this pixel through the screen-space shadow masks (shadow
    volumes or planar shadows: this sample's count, one mask per light). The vertex stage has
    no pixel: per-vertex lighting ignores them."""
    lines = "".join(
        f"  lit *= (i == {light}) ? "
        f"((texelFetch({mask_sampler(slot)}, ivec2(gl_FragCoord.xy), 0).r > 0.5) ? 0.0 : 1.0) : 1.0;\n"
        for slot, light in enumerate(mask_lights)
    )
    body = f"#ifdef GPU_FRAGMENT_SHADER\n{lines}#endif\n" if lines else ""
    return f"float screen_mask_factor(int i)\n{{\n  float lit = 1.0;\n{body}  return lit;\n}}\n"


def accumulate_glsl(count: int) -> str:
    """The sum of `count` sample textures at one pixel, in sample order."""
    lines = "".join(f"  sum += texelFetch(sample_{k}, p, 0);\n" for k in range(1, count))
    return f"vec4 sum_samples(ivec2 p)\n{{\n  vec4 sum = texelFetch(sample_0, p, 0);\n{lines}  return sum;\n}}\n"


def _bump_glsl(graph, bump) -> str:
    """The Bump node's height as a function of the position it is read at (the uv and object
    position the graphs read, renamed to arguments), and its constants: Cycles evaluates the
    height at P and at P + filter width x dP (svm_node_set_bump), and so does the shader."""
    strength, distance, width = (repr(float(v)) for v in bump[:3])
    object_space = "true" if len(bump) > 3 and bump[3] else "false"
    height = height_function("material_bump_height", graph)
    height = height.replace(
        "material_bump_height()", "material_bump_height(vec2 at_uv, vec3 at_object)"
    )
    height = height.replace("v_uv", "at_uv").replace("v_object_position", "at_object")
    return (
        f"{height}"
        f"const float LUCENT_BUMP_STRENGTH = {strength};\n"
        f"const float LUCENT_BUMP_DISTANCE = {distance};\n"
        f"const float LUCENT_BUMP_FILTER_WIDTH = {width};\n"
        f"const bool LUCENT_BUMP_OBJECT_SPACE = {object_space};\n"
    )


def _eavg_function() -> str:
    """Cycles' ggx_Eavg (32 values, addon/reference/principled_tables.py) as GLSL, read as
    Cycles reads it: one table, one definition."""
    from ..reference.principled_tables import GGX_EAVG

    values = ", ".join(repr(float(v)) for v in GGX_EAVG)
    return (
        f"const float LUCENT_GGX_EAVG[{len(GGX_EAVG)}] = float[{len(GGX_EAVG)}]({values});\n"
        "float ggx_eavg_at(float rough)\n{\n"
        f"  float x = clamp(rough, 0.0, 1.0) * {float(len(GGX_EAVG) - 1)};\n"
        f"  int i = min(int(x), {len(GGX_EAVG) - 1});\n"
        f"  int j = min(i + 1, {len(GGX_EAVG) - 1});\n"
        "  return lut_mix(LUCENT_GGX_EAVG[i], LUCENT_GGX_EAVG[j], x - float(i));\n}\n"
    )
