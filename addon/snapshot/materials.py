"""Materials to MaterialData: the Principled BSDF's Base Color (a value or an Image Texture on
a UV map), a Diffuse BSDF's Color, else the material's viewport colour."""

import zlib

import numpy as np

from ..core.models import model_setting_names
from ..core.scene_data import MaterialData, TextureData

MISSING_TEXTURE_COLOR = (1.0, 0.0, 1.0, 1.0)  # Blender's colour for an image it cannot load
_COLOR_INPUTS = {"BSDF_PRINCIPLED": "Base Color", "BSDF_DIFFUSE": "Color"}


def _surface_node(tree):
    outputs = [n for n in tree.nodes if n.type == "OUTPUT_MATERIAL"]
    active = [n for n in outputs if n.is_active_output] or outputs
    if not active:
        return None
    surface = active[0].inputs.get("Surface")
    if surface is None or not surface.is_linked:
        return None
    return surface.links[0].from_node


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 transfer function (what Blender's 'sRGB' colour space decodes)."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def extract_image(image, warnings) -> TextureData | None:
    width, height = image.size
    if width == 0 or height == 0 or not image.has_data and not image.pixels:
        warnings.append(f"image {image.name!r} has no pixels (missing file?)")
        return None
    pixels = np.empty(width * height * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    pixels = pixels.reshape(height, width, 4)
    space = image.colorspace_settings.name
    if not image.is_float and space == "sRGB":
        pixels[..., :3] = srgb_to_linear(pixels[..., :3])
    elif space not in ("sRGB", "Linear Rec.709", "Non-Color", "Linear"):
        warnings.append(f"image {image.name!r}: colour space {space!r} read as linear")
    # The key follows the pixels, so a painted or reloaded image is never drawn stale.
    return TextureData(key=f"{image.name_full}:{zlib.adler32(pixels.tobytes()):08x}", pixels=pixels)


MAX_EXPONENT = 1.0e4  # the Blinn-Phong exponent of Principled roughness 0 is capped here


def blinn_phong_exponent(roughness: float) -> float:
    """Principled roughness r to a Blinn-Phong exponent: alpha = r^2 (Disney/Burley 2012),
    n = 2 / alpha^2 - 2, the exponent whose lobe matches a Beckmann distribution of slope
    alpha (Walter et al. 2007, eq. 30)."""
    alpha = max(roughness, 0.0) ** 2
    if alpha <= 0.0:
        return MAX_EXPONENT
    return float(min(max(2.0 / alpha**2 - 2.0, 0.0), MAX_EXPONENT))


def dielectric_f0(ior: float, level: float) -> float:
    """Principled's normal-incidence reflectance: ((ior - 1) / (ior + 1))^2 scaled by
    2 * Specular IOR Level (0.5 keeps the IOR's own value, 0 removes the highlight)."""
    return ((ior - 1.0) / (ior + 1.0)) ** 2 * 2.0 * max(level, 0.0)


def _principled_models(data, node):
    """An untouched material's models, from its Principled BSDF (documented mapping)."""
    level = node.inputs.get("Specular IOR Level")
    ior = node.inputs.get("IOR")
    f0 = dielectric_f0(ior.default_value if ior else 1.5, level.default_value if level else 0.5)
    if f0 <= 0.0:
        return
    roughness = node.inputs.get("Roughness")
    tint = node.inputs.get("Specular Tint")
    data.specular_model = "BLINN_PHONG"
    data.energy_normalized = True
    data.exponent = blinn_phong_exponent(roughness.default_value if roughness else 0.5)
    data.specular_weight = f0
    if tint is not None and not tint.is_linked:
        data.specular_color = tuple(tint.default_value[:3])


def _lucent_models(data, settings):
    for name in model_setting_names():
        value = getattr(settings, name)
        setattr(
            data,
            name,
            tuple(value) if hasattr(value, "__len__") and not isinstance(value, str) else value,
        )


def extract_material(material, textures, warnings) -> MaterialData:
    data = MaterialData(key=material.name_full, base_color=tuple(material.diffuse_color))
    tree = material.node_tree if getattr(material, "use_nodes", True) else None
    node = _surface_node(tree) if tree is not None else None
    settings = getattr(material, "lucent", None)
    if settings is not None and settings.use_lucent_settings:
        _lucent_models(data, settings)
    elif node is not None and node.type == "BSDF_PRINCIPLED":
        _principled_models(data, node)
    if node is None or node.type not in _COLOR_INPUTS:
        return data
    socket = node.inputs[_COLOR_INPUTS[node.type]]
    if not socket.is_linked:
        data.base_color = tuple(socket.default_value)
        return data
    source = socket.links[0].from_node
    if source.type != "TEX_IMAGE" or source.image is None:
        warnings.append(
            f"material {material.name!r}: {socket.name} comes from a {source.type} node, "
            "which Lucent does not evaluate; using its unlinked value"
        )
        data.base_color = tuple(socket.default_value)
        return data
    texture = extract_image(source.image, warnings)
    if texture is None:
        data.base_color = MISSING_TEXTURE_COLOR
        return data
    textures[texture.key] = texture
    data.base_texture = texture.key
    vector = source.inputs.get("Vector")
    if vector is not None and vector.is_linked and vector.links[0].from_node.type == "UVMAP":
        data.uv_map = vector.links[0].from_node.uv_map or None
    return data
