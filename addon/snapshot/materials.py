"""Materials to MaterialData: the Principled BSDF's Base Color (a value or an Image Texture on
a UV map), a Diffuse BSDF's Color, else the material's viewport colour."""

from dataclasses import replace

import numpy as np

from ..core.limits import MATERIAL_TEXTURES_MAX
from ..core.material_ir import PRINCIPLED_GRAPH_INPUTS, ClampValue, Const, MathOp
from ..core.models import model_setting_names
from ..core.scene_data import MaterialData, PrincipledData
from .displacement import read_displacement
from .image_cache import extract_image
from .node_graph import GraphReader
from .surface_nodes import mix_weights, resolve_surface

_COLOR_INPUTS = {"BSDF_PRINCIPLED": "Base Color", "BSDF_DIFFUSE": "Color", "BSDF_GLOSSY": "Color"}


# The Principled sockets of material_ir.PRINCIPLED_GRAPH_INPUTS.
GRAPH_INPUT_SOCKETS = {
    "transmission": "Transmission Weight",
    "coat_weight": "Coat Weight",
    "coat_tint": "Coat Tint",
    "emission_strength": "Emission Strength",
    "sheen_weight": "Sheen Weight",
    "sheen_roughness": "Sheen Roughness",
    "sheen_tint": "Sheen Tint",
    "anisotropic": "Anisotropic",
    "anisotropic_rotation": "Anisotropic Rotation",
    "diffuse_roughness": "Diffuse Roughness",
    "ior": "IOR",
    "specular_ior_level": "Specular IOR Level",
    "specular_tint": "Specular Tint",
    "coat_roughness": "Coat Roughness",
    "coat_ior": "Coat IOR",
}
# PrincipledData fields read from the node's unlinked values (Emission apart: colour x strength).
_PRINCIPLED_INPUTS = {
    "metallic": "Metallic",
    "roughness": "Roughness",
    **{k: v for k, v in GRAPH_INPUT_SOCKETS.items() if k != "emission_strength"},
}
# Inputs Lucent does not evaluate yet (docs/MATERIALS.md): a value other than the default is
# named in a warning.
_UNSUPPORTED_INPUTS = {
    "Subsurface Weight": 0.0,
    "Thin Film Thickness": 0.0,
}
# What the render shows instead (docs/MATERIALS.md: subsurface measured 7.5 % against Cycles,
# as EEVEE's 7.4 %).
_UNSUPPORTED_AS = {"Subsurface Weight": "drawn as diffuse, without its blur"}


def _value(node, name, default):
    socket = node.inputs.get(name)
    if socket is None:
        return default
    value = socket.default_value
    return tuple(value[:3]) if hasattr(value, "__len__") else float(value)


def _principled(material, node, warnings) -> PrincipledData:
    """An untouched material's Principled BSDF, read from the node's unlinked values."""
    values = {
        field: _value(node, name, getattr(PrincipledData, field))
        for field, name in _PRINCIPLED_INPUTS.items()
    }
    emission = np.asarray(_value(node, "Emission Color", (1.0, 1.0, 1.0)), np.float64)
    strength = _value(node, "Emission Strength", 0.0)
    values["emission"] = tuple(emission * strength)
    values["emission_strength"] = strength
    graphs = (
        "Base Color",
        "Normal",
        "Emission Color",
        "Roughness",
        "Metallic",
        "Alpha",
        *GRAPH_INPUT_SOCKETS.values(),
    )
    if _tangent_node(node) is not None:
        graphs = (*graphs, "Tangent")  # _anisotropic_tangent reads it
    graphs = (*graphs, "Coat Normal")  # _coat_normal reads it (or warns)
    linked = [s.name for s in node.inputs if s.is_linked and s.name not in graphs]
    ignored = [n for n, d in _UNSUPPORTED_INPUTS.items() if abs(_value(node, n, d) - d) > 1e-6]
    if linked or ignored:
        warnings.append(
            f"material {material.name!r}: Principled "
            + ", ".join(
                [
                    *(f"{n} (linked: its unlinked value)" for n in linked),
                    *(f"{n} ({_UNSUPPORTED_AS.get(n, 'not evaluated')})" for n in ignored),
                ]
            )
        )
    return PrincipledData(**values)


# Blender 4.3 gave Cycles' Oren-Nayar its current form (Fujii's model with OpenPBR's multiple
# scattering, the Principled BSDF's Diffuse Roughness); 4.2's is the older one.
_OREN_NAYAR_SINCE = (4, 3, 0)


def _rough_diffuse(material, node, warnings):
    """A Diffuse BSDF with a Roughness: Cycles' Oren-Nayar closure, which the Principled
    BSDF's diffuse part is with that Diffuse Roughness and no specular. None where it is
    Lambert (roughness below Cycles' 1e-5)."""
    import bpy

    from ..reference.principled import ROUGH_DIFFUSE_MIN

    socket = node.inputs["Roughness"]
    roughness = float(socket.default_value)
    if socket.is_linked:
        warnings.append(
            f"material {material.name!r}: Diffuse BSDF Roughness (linked: its unlinked value)"
        )
    if roughness < ROUGH_DIFFUSE_MIN:
        return None
    if tuple(bpy.app.version) < _OREN_NAYAR_SINCE:
        warnings.append(
            f"material {material.name!r}: Diffuse BSDF Roughness is not evaluated before "
            "Blender 4.3 (its Oren-Nayar differs); drawn as Lambert"
        )
        return None
    return PrincipledData(specular_ior_level=0.0, diffuse_roughness=roughness)


# Glossy BSDF distributions Lucent draws (Cycles' GGX with and without its energy
# compensation); the others are drawn as Multiscatter GGX, with a warning.
_GLOSSY_DISTRIBUTIONS = ("MULTI_GGX", "GGX")


def _glossy(material, node, warnings):
    """A Glossy BSDF: a closure stack of one GGX lobe, Fresnel constant = its Color (the
    material's base colour), α = Roughness², as Cycles' microfacet closure."""
    distribution = getattr(node, "distribution", "MULTI_GGX")
    if distribution not in _GLOSSY_DISTRIBUTIONS:
        warnings.append(
            f"material {material.name!r}: Glossy BSDF {distribution} is drawn as Multiscatter GGX"
        )
        distribution = "MULTI_GGX"
    anisotropy = node.inputs.get("Anisotropy")
    if anisotropy is not None and (anisotropy.is_linked or anisotropy.default_value != 0.0):
        warnings.append(f"material {material.name!r}: Glossy BSDF Anisotropy is not evaluated")
    return PrincipledData(
        roughness=float(node.inputs["Roughness"].default_value),
        specular_ior_level=0.0,
        glossy=distribution,
    )


def _lucent_models(data, settings):
    for name in model_setting_names():
        value = getattr(settings, name)
        setattr(
            data,
            name,
            tuple(value) if hasattr(value, "__len__") and not isinstance(value, str) else value,
        )


def extract_material(material, textures, warnings, aovs=None) -> MaterialData:
    """`material` as Lucent shades it; `aovs`: the view layer's shader AOVs (aovs.ShaderAov),
    whose AOV Output inputs alone are read (None: every node's both inputs)."""
    data = MaterialData(
        key=material.name_full,
        name=material.name,
        pass_index=int(material.pass_index),
        base_color=tuple(material.diffuse_color),
        alpha_mode="BLENDED"
        if getattr(material, "surface_render_method", "DITHERED") == "BLENDED"
        else "HASHED",
        transparency_overlap=bool(getattr(material, "use_transparency_overlap", True)),
        backface_culling=bool(material.use_backface_culling),
        transparent_shadow=bool(getattr(material, "use_transparent_shadow", True)),
        bump_map_correction=bool(
            getattr(getattr(material, "cycles", None), "use_bump_map_correction", True)
        ),
    )
    tree = material.node_tree if getattr(material, "use_nodes", True) else None
    surface = resolve_surface(tree, material, warnings) if tree is not None else None
    node = surface.node if surface is not None else None
    settings = getattr(material, "lucent", None)
    uses_models = settings is not None and settings.use_lucent_settings
    if settings is not None:
        bands = int(settings.cel_bands)
        data.cel_bands = bands if bands >= 2 else 0  # one tone is no band: smooth
    if uses_models:
        _lucent_models(data, settings)
    elif node is not None and node.type == "BSDF_PRINCIPLED":
        data.principled = _principled(material, node, warnings)
    elif node is not None and node.type == "BSDF_DIFFUSE":
        data.principled = _rough_diffuse(material, node, warnings)
    elif node is not None and node.type == "BSDF_GLOSSY":
        data.principled = _glossy(material, node, warnings)
    mixed = not uses_models and surface is not None and surface.second is not None
    if mixed and data.principled is None:
        data.principled = PrincipledData(specular_ior_level=0.0)  # a Lambert Diffuse BSDF
    if node is not None and node.type in _COLOR_INPUTS:
        _normal_map(data, material, node, textures, warnings)
    if data.principled is not None and node.type == "BSDF_PRINCIPLED":
        _coat_normal(data, material, node, textures, warnings)
    reader = GraphReader(material, textures, warnings)
    if node is not None and node.type == "EMISSION" and not uses_models:
        _emission_shader(data, node, reader)
    elif node is None or node.type not in _COLOR_INPUTS:
        return data
    else:
        _bsdf_graphs(data, node, reader)
        _bump(data, node, reader)
        read_displacement(data, material, tree, reader, warnings)
        if mixed:
            _second_shader(data, material, surface, reader, warnings)
    data.aov_graphs = _aov_graphs(tree, reader, aovs)
    alpha = node.inputs.get("Alpha") if data.principled is not None else None
    data.alpha_graph = _alpha_graph(surface, alpha, reader)
    reader.finish()
    if len(reader.slots) > MATERIAL_TEXTURES_MAX:
        warnings.append(
            f"material {material.name!r}: {len(reader.slots)} images, at most "
            f"{MATERIAL_TEXTURES_MAX}; using its unlinked colours"
        )
        data.base_color_graph = data.emission_graph = None
        data.roughness_graph = data.metallic_graph = data.bump_graph = None
        data.input_graphs = data.aov_graphs = ()
        data.alpha_graph = _alpha_graph(surface, alpha, None)
        data.second, data.mix_weights = None, ()
        return data
    data.texture_slots = tuple(reader.slots)
    data.color_attribute = reader.color_attribute
    data.extra_uv_maps = tuple(reader.uv_maps)
    # Anisotropic lobes turn about Cycles' default tangent, made from the Generated coordinate.
    data.needs_generated = reader.needs_generated or _anisotropic(data)
    return data


def _anisotropic(data) -> bool:
    graphs = any(name.startswith("anisotropic") for name, _g in data.input_graphs)
    own = data.principled is not None and (data.principled.anisotropic > 0.0 or graphs)
    return own or (data.second is not None and _anisotropic(data.second))


def _second_shader(data, material, surface, reader, warnings):
    """The second BSDF of a Mix or Add Shader: its own Principled closure stack and graphs
    (images on the same slots), drawn with the first shader's normal, weighed as Cycles
    weighs the two (surface_nodes.mix_weights). Diffuse Roughness is not mixed (the two
    Oren-Nayar terms depend on each albedo): both are drawn Lambert, with a warning."""
    node = surface.second
    second = MaterialData(key=f"{data.key} (second shader)")
    if node.type == "BSDF_PRINCIPLED":
        second.principled = _principled(material, node, warnings)
    elif node.type == "BSDF_GLOSSY":
        second.principled = _glossy(material, node, warnings)
    else:
        second.principled = _rough_diffuse(material, node, warnings) or PrincipledData(
            specular_ior_level=0.0
        )
    _bsdf_graphs(second, node, reader)
    if _normal_source(node) != _normal_source(surface.node):
        warnings.append(
            f"material {material.name!r}: the second shader's Normal differs from the first's; "
            "both are drawn with the first's"
        )
    alpha = node.inputs.get("Alpha")
    if alpha is not None and (alpha.is_linked or alpha.default_value < 1.0):
        warnings.append(f"material {material.name!r}: the second shader's Alpha is not evaluated")
    rough = [m for m in (data, second) if m.principled.diffuse_roughness > 0.0]
    rough += [m for m in (data, second) if any(n == "diffuse_roughness" for n, _ in m.input_graphs)]
    if rough:
        warnings.append(
            f"material {material.name!r}: Diffuse Roughness in a mixed shader is drawn as Lambert"
        )
        for m in (data, second):
            m.principled = replace(m.principled, diffuse_roughness=0.0)
            m.input_graphs = tuple(g for g in m.input_graphs if g[0] != "diffuse_roughness")
    data.second = second
    data.mix_weights = mix_weights(surface, reader.scalar)


def _normal_source(node):
    """What feeds a BSDF's Normal (None: unlinked), to tell whether two shaders share it."""
    socket = node.inputs.get("Normal")
    if socket is None or not socket.is_linked:
        return None
    link = socket.links[0]
    return (link.from_node.name, link.from_socket.identifier)


def _tangent_node(node):
    """The Tangent node on a Principled BSDF's Tangent input, else None."""
    socket = node.inputs.get("Tangent")
    if socket is None or not socket.is_linked:
        return None
    source = socket.links[0].from_node
    return source if source.type == "TANGENT" else None


def _anisotropic_tangent(data, node):
    """The Tangent node's direction (variant.ANISOTROPIC_TANGENTS): radial about an axis of
    the Generated coordinate, or a UV map's MikkTSpace tangent (the mesh's tangents, on that
    map)."""
    tangent = _tangent_node(node)
    if tangent is None:
        return
    if tangent.direction_type == "UV_MAP":
        data.anisotropic_tangent = "UV_MAP"
        data.needs_tangents = True
        data.uv_map = data.uv_map or (tangent.uv_map or None)
    else:
        data.anisotropic_tangent = f"RADIAL_{tangent.axis}"


def _input_graphs(data, node, reader):
    """The other linked Principled inputs as per-pixel graphs. A linked Emission Strength
    multiplies the Emission Color in the shader, so that colour becomes a graph (a constant
    one where unlinked)."""
    graphs = []
    for name, socket_name in GRAPH_INPUT_SOCKETS.items():
        color = PRINCIPLED_GRAPH_INPUTS[name] == "vec3"
        graph = _linked_graph(reader, node.inputs.get(socket_name), color)
        if graph is not None:
            graphs.append((name, graph))
    data.input_graphs = tuple(graphs)
    if any(name == "emission_strength" for name, _g in graphs) and data.emission_graph is None:
        data.emission_graph = Const(tuple(node.inputs["Emission Color"].default_value[:3]))


def _emission_shader(data, node, reader):
    """An Emission shader: radiance Color x Strength, as a Principled BSDF that reflects
    nothing (black base, no specular), which Cycles' emission closure is."""
    strength = float(node.inputs["Strength"].default_value)
    color = reader.color(node.inputs["Color"])
    constant = isinstance(color, Const)
    emission = np.asarray(color.value[:3] if constant else (1.0, 1.0, 1.0)) * strength
    data.base_color = (0.0, 0.0, 0.0, 1.0)
    data.principled = PrincipledData(
        base_color=(0.0, 0.0, 0.0),
        specular_ior_level=0.0,
        emission=tuple(emission),
        emission_strength=strength,
    )
    if not constant:
        data.emission_graph = color


def _aov_graphs(tree, reader, aovs) -> tuple:
    """The tree's AOV Output nodes (not muted) as (name, Color graph, Value graph); Cycles
    writes both inputs, the view layer's AOV of that name reads the one of its type, so only
    that one is read where `aovs` are given (None for the other: an image only the unread
    input samples takes no texture slot), and a node no AOV reads is skipped."""
    kinds = None if aovs is None else {aov.name: aov.is_color for aov in aovs}
    out = []
    for node in tree.nodes:
        if node.type != "OUTPUT_AOV" or node.mute or not node.aov_name:
            continue
        is_color = None if kinds is None else kinds.get(node.aov_name)
        if kinds is not None and is_color is None:
            continue
        color = reader.color(node.inputs["Color"]) if is_color in (None, True) else None
        value = reader.scalar(node.inputs["Value"]) if is_color in (None, False) else None
        out.append((node.aov_name, color, value))
    return tuple(out)


def _bsdf_graphs(data, node, reader):
    """A Principled or Diffuse BSDF's colour and scalar inputs, from their graphs."""
    socket = node.inputs[_COLOR_INPUTS[node.type]]
    base = reader.color(socket)
    if isinstance(base, Const):
        data.base_color = (*base.value[:3], 1.0)
    else:
        data.base_color = tuple(socket.default_value)
        data.base_color_graph = base
    _share_base_color(data)
    if node.type == "BSDF_GLOSSY" and data.principled is not None:
        data.roughness_graph = _linked_graph(reader, node.inputs.get("Roughness"))
    if data.principled is None or node.type != "BSDF_PRINCIPLED":
        return
    data.emission_graph = _linked_graph(reader, node.inputs.get("Emission Color"), color=True)
    _input_graphs(data, node, reader)
    _anisotropic_tangent(data, node)
    data.roughness_graph = _linked_graph(reader, node.inputs.get("Roughness"))
    data.metallic_graph = _linked_graph(reader, node.inputs.get("Metallic"))


def _linked_graph(reader, socket, color=False):
    """The graph on a linked `socket` (a colour or a scalar one), None where it is unlinked
    or its graph is a constant (the unlinked values the material block already holds)."""
    if socket is None or not socket.is_linked:
        return None
    graph = reader.color(socket) if color else reader.scalar(socket)
    return None if isinstance(graph, Const) else graph


def _clamped(graph):
    return ClampValue(graph, Const((0.0,)), Const((1.0,)))


def _alpha_graph(surface, alpha, reader):
    """The surface's coverage: the Principled Alpha times a Transparent mix's weight, each
    clamped to [0, 1] as Cycles clamps them. None where it is 1 (opaque). `reader` None: the
    unlinked values only (a material past the image limit)."""

    def read(socket):
        if reader is None or not socket.is_linked:
            return Const((float(socket.default_value),))
        return reader.scalar(socket)

    parts = []
    if alpha is not None:
        parts.append(read(alpha))
    if surface.coverage is not None:
        fac = read(surface.coverage)
        parts.append(fac if surface.transparent_first else MathOp("SUBTRACT", Const((1.0,)), fac))
    parts = [p for p in parts if not (isinstance(p, Const) and p.value[0] >= 1.0)]
    if not parts:
        return None
    if len(parts) == 1:
        return parts[0]  # the shader clamps the alpha it reads
    return MathOp("MULTIPLY", _clamped(parts[0]), _clamped(parts[1]))


def _share_base_color(data):
    if data.principled is not None:
        data.principled = replace(data.principled, base_color=tuple(data.base_color[:3]))


def _bump(data, node, reader):
    """A Bump node on the BSDF's Normal (its own Normal unlinked, or a Normal Map's, which
    _normal_map reads and the shader applies first, as Cycles): the Height graph, Strength,
    Distance and Filter Width (unlinked values; Blender 4.2 has no Filter Width: a whole
    differential, as its Cycles), Invert."""
    socket = node.inputs.get("Normal")
    if socket is None or not socket.is_linked or socket.links[0].from_node.type != "BUMP":
        return
    bump = socket.links[0].from_node
    height = reader.scalar(bump.inputs["Height"])
    if isinstance(height, Const):
        return  # a constant height bumps nothing
    distance = float(bump.inputs["Distance"].default_value)
    data.bump_graph = height
    width = bump.inputs.get("Filter Width")
    data.bump = (
        float(bump.inputs["Strength"].default_value),
        -distance if bump.invert else distance,
        max(float(width.default_value), 1e-4) if width is not None else 1.0,
    )


def _bump_input_normal_map(bump):
    """The Normal Map node on a Bump node's Normal input, else None."""
    normal = bump.inputs["Normal"]
    if not normal.is_linked or normal.links[0].from_node.type != "NORMAL_MAP":
        return None
    return normal.links[0].from_node


def _normal_map(data, material, node, textures, warnings):
    """A Normal Map node (tangent, object or world space) on the BSDF's Normal, fed by an
    Image Texture."""
    socket = node.inputs.get("Normal")
    if socket is None or not socket.is_linked:
        return
    source = socket.links[0].from_node
    if source.type == "BUMP":
        chained = _bump_input_normal_map(source)
        if chained is None:
            if source.inputs["Normal"].is_linked:
                warnings.append(
                    f"material {material.name!r}: a Bump node's Normal from a "
                    f"{source.inputs['Normal'].links[0].from_node.type} node is not "
                    "evaluated; bumping the mesh normal"
                )
            return  # _bump alone
        source = chained  # the Normal Map first, then the Bump on its normal
    color = source.inputs.get("Color") if source.type == "NORMAL_MAP" else None
    image_node = color.links[0].from_node if color is not None and color.is_linked else None
    if source.type != "NORMAL_MAP" or image_node is None:
        warnings.append(
            f"material {material.name!r}: Normal from a {source.type} node "
            f"({getattr(source, 'space', '')}) is not evaluated; using the mesh normal"
        )
        return
    mapping = _normal_map_image(material, source, image_node, textures, warnings)
    if mapping is None:
        return
    data.normal_texture, data.normal_strength, data.normal_space = mapping
    data.needs_tangents = source.space == "TANGENT"
    settings = getattr(material, "lucent", None)
    if settings is not None and source.space == "TANGENT":
        data.normal_map_method = settings.normal_map_method
    if source.uv_map:
        data.uv_map = data.uv_map or source.uv_map


def _normal_map_image(material, source, image_node, textures, warnings):
    """A Normal Map node's (image key, Strength, space), its image kept in `textures`; None
    (with a warning) where its colour is not an image."""
    if image_node.type != "TEX_IMAGE" or image_node.image is None:
        warnings.append(f"material {material.name!r}: Normal Map colour not from an image")
        return None
    texture = extract_image(image_node.image, warnings)
    if texture is None:
        return None
    textures[texture.key] = texture
    strength = source.inputs.get("Strength")
    return texture.key, float(strength.default_value) if strength is not None else 1.0, source.space


def _coat_normal(data, material, node, textures, warnings):
    """A linked Coat Normal (scene_data.COAT_NORMALS): the BSDF's own Normal where the same
    output feeds both, or a Normal Map node of its own on an image, read on the material's UV
    map (and, in tangent space, its tangents). Cycles connects an unlinked one to the smooth
    shading normal, which the coat keeps otherwise."""
    socket = node.inputs.get("Coat Normal")
    if socket is None or not socket.is_linked:
        return
    link = socket.links[0]
    if (link.from_node.name, link.from_socket.identifier) == _normal_source(node):
        data.coat_normal = "SHADING"
        return
    source = link.from_node
    color = source.inputs.get("Color") if source.type == "NORMAL_MAP" else None
    if color is None or not color.is_linked:
        warnings.append(
            f"material {material.name!r}: Coat Normal from a {source.type} node is not "
            "evaluated; the coat keeps the smooth normal"
        )
        return
    uv_map = (source.uv_map or None) if source.space == "TANGENT" else None
    if uv_map is not None and data.uv_map is not None and uv_map != data.uv_map:
        warnings.append(
            f"material {material.name!r}: the Coat Normal's UV map {uv_map!r} differs from "
            f"the material's {data.uv_map!r}; the coat keeps the smooth normal"
        )
        return
    mapping = _normal_map_image(material, source, color.links[0].from_node, textures, warnings)
    if mapping is None:
        return
    data.coat_normal = "MAP"
    data.coat_normal_texture, data.coat_normal_strength, data.coat_normal_space = mapping
    if source.space == "TANGENT":
        data.needs_tangents = True
        data.uv_map = data.uv_map or uv_map
