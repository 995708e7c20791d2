"""Each lighting model and shading method of thesis ch. 6, defined once.

Everything else derives from these tables: the material properties and their enum items
(properties.py), the panel's parameter list (ui.py), what the snapshot copies from
`material.lucent` (snapshot/materials.py), where a parameter sits in the MaterialBlock
(blocks.pack_material), the GLSL each variant compiles (variant.py) and the float64 twin each
model is tested against (addon/reference/). Pure Python: no bpy, no gpu.
"""

from dataclasses import dataclass, field

from ..reference.diffuse import oren_nayar_ab


@dataclass(frozen=True)
class Parameter:
    """A material setting: a `material.lucent` property and a MaterialData field."""

    name: str
    label: str
    description: str
    kind: str  # FLOAT | BOOL | DIRECTION | COLOR
    default: object
    limits: dict = field(default_factory=dict)  # min / max / soft_min / soft_max
    # Where the value goes in the MaterialBlock: (member, first component), packed through
    # `pack` (a function of the value returning the components) or as is. None: a
    # compile-time option (it selects GLSL, see LightingModel.glsl).
    slot: tuple | None = None
    pack: object = None

    def components(self, value) -> tuple:
        packed = self.pack(value) if self.pack is not None else value
        return tuple(packed) if isinstance(packed, tuple | list) else (packed,)


def _float(name, label, description, default, slot, pack=None, **limits):
    return Parameter(name, label, description, "FLOAT", default, limits, slot, pack)


def _option(name, label, description, default):
    return Parameter(name, label, description, "BOOL", default)


PARAMETERS = {
    p.name: p
    for p in (
        _float(
            "diffuse_weight",
            "Diffuse Weight",
            "",
            1.0,
            ("weights", 0),
            min=0.0,
            soft_max=1.0,
            max=10.0,
        ),
        _float(
            "specular_weight",
            "Specular Weight",
            "",
            0.5,
            ("weights", 1),
            min=0.0,
            soft_max=1.0,
            max=10.0,
        ),
        Parameter(
            "specular_color",
            "Specular Color",
            "",
            "COLOR",
            (1.0, 1.0, 1.0),
            {"min": 0.0, "soft_max": 1.0},
            ("specular_color", 0),
        ),
        _float(
            "roughness",
            "Roughness",
            "Oren-Nayar sigma (radians)",
            0.3,
            ("roughness", 0),
            pack=oren_nayar_ab,  # the shader reads A and B, computed once here
            min=0.0,
            soft_max=1.0,
            max=10.0,
        ),
        _float(
            "minnaert_m",
            "Darkening",
            "Minnaert exponent m (1: Lambert)",
            1.0,
            ("weights", 3),
            min=0.0,
            soft_max=2.0,
            max=4.0,
        ),
        _float(
            "exponent",
            "Exponent",
            "Specular exponent n",
            50.0,
            ("weights", 2),
            min=0.0,
            soft_max=1000.0,
            max=10000.0,
        ),
        _float(
            "ward_sigma",
            "Sigma",
            "Ward lobe width (RMS slope)",
            0.2,
            ("roughness", 2),
            min=1e-4,
            soft_max=1.0,
            max=10.0,
        ),
        _float(
            "ward_sigma_x", "Sigma X", "", 0.1, ("anisotropy", 0), min=1e-4, soft_max=1.0, max=10.0
        ),
        _float(
            "ward_sigma_y", "Sigma Y", "", 0.3, ("anisotropy", 1), min=1e-4, soft_max=1.0, max=10.0
        ),
        Parameter(
            "anisotropy_direction",
            "Direction",
            "Object-space direction; the tangent is N x direction",
            "DIRECTION",
            (0.0, 0.0, 1.0),
            {},
            ("anisotropy_direction", 0),
        ),
        _float(
            "reflectivity",
            "Reflectivity",
            "The share of the world's radiance the environment mapping reflects",
            0.5,
            ("surface_detail", 2),
            min=0.0,
            max=1.0,
        ),
        _float(
            "embm_scale",
            "dU/dV Scale",
            "EMBM's bump matrix (a uniform scale): the environment map's texture offset per "
            "unit of the normal map's tangent-space slope (1/pi matches a mirror at the "
            "equator seen head-on)",
            0.3183,
            ("surface_detail", 3),
            min=0.0,
            soft_max=1.0,
            max=10.0,
        ),
        _option(
            "ward_exact",
            "Exact Exponent",
            "Ward's exact exponent; off: the thesis's cheaper approximation",
            True,
        ),
        _option(
            "per_vertex_half_vector",
            "Half Vector per Vertex",
            "Blinn-Phong's H computed per vertex and interpolated (the thesis's cheaper form, "
            "first lights only); off: exact per pixel",
            False,
        ),
        _option(
            "energy_normalized",
            "Energy Normalized",
            "Scale Phong/Blinn-Phong so the lobe conserves energy",
            False,
        ),
    )
}


@dataclass(frozen=True)
class LightingModel:
    """One diffuse or specular model. `glsl(options)` is the expression material_diffuse /
    material_specular return (per unit albedo or specular weight: BRDF * cos), where
    `options` holds the model's boolean parameters that are on; `twin` names the float64
    function in addon/reference/ it is tested against."""

    id: str
    label: str
    description: str
    role: str  # DIFFUSE | SPECULAR
    parameters: tuple  # PARAMETERS names, in panel order
    glsl: object  # options (frozenset of names) -> GLSL expression
    twin: str = ""
    tangent_frame: bool = False  # reads T and B (anisotropic models)

    @property
    def options(self) -> tuple:
        """The boolean parameters that select GLSL for this model."""
        return tuple(p for p in self.parameters if PARAMETERS[p].kind == "BOOL")


def _blinn_phong(options):
    if "energy_normalized" in options:
        return "specular_blinn_phong_normalized(N, light_half_vector(L, V, i), L, n)"
    # specular_blinn_phong sees only N and H: light and eye must be in front here.
    return (
        "(dot(N, L) > 0.0 && dot(N, V) > 0.0) ? "
        "specular_blinn_phong(N, light_half_vector(L, V, i), n) : 0.0"
    )


def _ward_aniso(options):
    name = "specular_ward_aniso" if "ward_exact" in options else "specular_ward_aniso_fast"
    return f"{name}(N, L, V, T, B, material_block.anisotropy.x, material_block.anisotropy.y)"


_DIFFUSE = (
    LightingModel(
        "LAMBERT",
        "Lambert",
        "Ideal diffuse: albedo / pi (Lambert 1760)",
        "DIFFUSE",
        (),
        lambda o: "diffuse_lambert(dot(N, L))",
        "diffuse.diffuse_lambert",
    ),
    LightingModel(
        "OREN_NAYAR",
        "Oren-Nayar",
        "Rough diffuse surfaces (Oren & Nayar 1994)",
        "DIFFUSE",
        ("roughness",),
        lambda o: "diffuse_oren_nayar(N, L, V, material_block.roughness.x, "
        "material_block.roughness.y)",
        "diffuse.diffuse_oren_nayar",
    ),
    LightingModel(
        "MINNAERT",
        "Minnaert",
        "Darkened limb, e.g. velvet or the Moon (Minnaert 1941)",
        "DIFFUSE",
        ("minnaert_m",),
        lambda o: "diffuse_minnaert(dot(N, L), dot(N, V), material_block.weights.w)",
        "diffuse.diffuse_minnaert",
    ),
)
_SPECULAR = (
    LightingModel("NONE", "None", "No highlight", "SPECULAR", (), lambda o: "0.0"),
    LightingModel(
        "PHONG",
        "Phong",
        "(R.V)^n (Phong 1975)",
        "SPECULAR",
        ("exponent", "energy_normalized"),
        lambda o: (
            "specular_phong_normalized(N, L, V, n)"
            if "energy_normalized" in o
            else "specular_phong(N, L, V, n)"
        ),
        "specular.specular_phong",
    ),
    LightingModel(
        "BLINN_PHONG",
        "Blinn-Phong",
        "(N.H)^n (Blinn 1977)",
        "SPECULAR",
        ("exponent", "energy_normalized", "per_vertex_half_vector"),
        _blinn_phong,
        "specular.specular_blinn_phong",
    ),
    LightingModel(
        "SCHLICK",
        "Schlick",
        "Rational approximation of (R.V)^n (Schlick 1994)",
        "SPECULAR",
        ("exponent",),
        lambda o: "specular_schlick(N, L, V, n)",
        "specular.specular_schlick",
    ),
    LightingModel(
        "WARD_ISO",
        "Ward Isotropic",
        "Gaussian lobe of width sigma (Ward 1992)",
        "SPECULAR",
        ("ward_sigma",),
        lambda o: "specular_ward_iso(N, L, V, material_block.roughness.z)",
        "specular.specular_ward_iso",
    ),
    LightingModel(
        "WARD_ANISO",
        "Ward Anisotropic",
        "Elliptic lobe, sigma x and y (Ward 1992)",
        "SPECULAR",
        ("ward_sigma_x", "ward_sigma_y", "anisotropy_direction", "ward_exact"),
        _ward_aniso,
        "specular.specular_ward_aniso",
        tangent_frame=True,
    ),
)
DIFFUSE_MODELS = {m.id: m for m in _DIFFUSE}
SPECULAR_MODELS = {m.id: m for m in _SPECULAR}


@dataclass(frozen=True)
class ShadingMethod:
    """Where lighting is evaluated (thesis 6.4): `vertex_diffuse` / `vertex_specular` in the
    vertex stage (interpolated, or constant per triangle when `flat`), the rest per pixel."""

    id: str
    label: str
    description: str
    vertex_diffuse: bool
    vertex_specular: bool
    flat: bool = False

    @property
    def per_pixel_normal(self) -> bool:
        return not self.vertex_specular


SHADING_METHODS = {
    s.id: s
    for s in (
        ShadingMethod(
            "FLAT",
            "Flat",
            "One lighting evaluation per triangle, with its face normal",
            True,
            True,
            True,
        ),
        ShadingMethod(
            "GOURAUD", "Gouraud", "Lighting per vertex, colours interpolated", True, True
        ),
        ShadingMethod(
            "PER_PIXEL",
            "Per Pixel",
            "Normals interpolated, lighting per pixel (Phong shading)",
            False,
            False,
        ),
        ShadingMethod("HYBRID", "Hybrid", "Diffuse per vertex, specular per pixel", True, False),
    )
}

# Settings every Lucent material has, whatever its models.
COMMON_PARAMETERS = ("diffuse_weight", "specular_color", "specular_weight")


def enum_items(table) -> tuple:
    """(identifier, label, description) for a Blender EnumProperty."""
    return tuple((m.id, m.label, m.description) for m in table.values())


# Environment mapping of the thesis models (thesis 7.1.2): the world's radiance along the
# mirror direction, perturbed by the normal map per pixel (REFLECT) or by EMBM's dU/dV offset
# of the environment map's coordinates (EMBM).
ENVIRONMENT_MAPPINGS = {
    "NONE": ("None", "No environment reflection"),
    "REFLECT": (
        "Per-Pixel Normal",
        "The world along the mirror direction about the normal-mapped normal",
    ),
    "EMBM": (
        "EMBM (dU/dV)",
        "Thesis 7.1.2: the world's map read at the unperturbed mirror direction's coordinates "
        "offset by the normal map's slope times dU/dV Scale",
    ),
}


def visible_parameters(diffuse: str, specular: str, environment: str = "NONE") -> list:
    """The material settings a panel draws for these models, in order."""
    names = ["diffuse_model", *DIFFUSE_MODELS[diffuse].parameters, "diffuse_weight"]
    names.append("specular_model")
    if specular != "NONE":
        names += ["specular_color", "specular_weight", *SPECULAR_MODELS[specular].parameters]
    names.append("environment_mapping")
    if environment != "NONE":
        names.append("reflectivity")
    if environment == "EMBM":
        names.append("embm_scale")
    return [*names, "shading_method"]


def model_setting_names() -> tuple:
    """Every `material.lucent` setting a MaterialData copies: the choices, then the parameters."""
    return ("diffuse_model", "specular_model", "shading_method", "environment_mapping", *PARAMETERS)


def active_options(material) -> frozenset:
    """The specular model's boolean options that are on for `material` (a MaterialData);
    the per-vertex half vector only where H is evaluated per pixel anyway."""
    model = SPECULAR_MODELS[material.specular_model]
    on = {name for name in model.options if getattr(material, name)}
    if not SHADING_METHODS[material.shading_method].per_pixel_normal:
        on.discard("per_vertex_half_vector")
    return frozenset(on)
