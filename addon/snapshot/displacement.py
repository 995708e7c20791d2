"""The Material Output's Displacement as Cycles renders it with the material's Displacement
method Bump Only (Blender's default, `material.displacement_method`): a Displacement node's
offset (Height - Midlevel) x Scale along the normal bumps the shading normal, as Cycles'
bump_from_displacement does (a Bump of Strength 1 and Distance 1 on the offset, whose normal
every closure reads). The other methods move Cycles' geometry; Lucent draws that relief by
parallax occlusion mapping (shaders/surface/parallax.glsl) over the same bump. Material →
Settings → Surface Mapping (material.lucent.surface_mapping) overrides the choice. Docs:
docs/SURFACE_DETAIL.md "Displacement as bump", "Parallax occlusion mapping"."""

import bpy

from ..core.material_ir import Const, MathOp
from ..core.surface.parallax_options import PARALLAX_MODES, read_parallax_options
from .surface_nodes import linked_node, material_output


def displacement_filter_width() -> float:
    """The share of the pixel's footprint Cycles' bump from displacement steps: the Bump
    node's default Filter Width, 0.1, where it has one (Blender 4.4+); a whole differential
    before (as Lucent's Bump reads Blender 4.2's)."""
    return 0.1 if bpy.app.version >= (4, 4, 0) else 1.0


def read_displacement(data, material, tree, reader, warnings):
    """Set `data.bump_graph` and `data.bump` from the Displacement output, where it is used."""
    output = material_output(tree)
    node = linked_node(output.inputs.get("Displacement")) if output is not None else None
    if node is None:
        return
    name = material.name
    if node.type != "DISPLACEMENT":
        warnings.append(
            f"material {name!r}: a {node.bl_label or node.type} on the Displacement output is "
            "not evaluated (a Displacement node is); drawn without displacement"
        )
        return
    if data.bump_graph is not None or data.normal_texture is not None:
        warnings.append(
            f"material {name!r}: its Displacement is not combined with the BSDF's own Normal "
            "(a Bump or Normal Map); drawn with the Normal only"
        )
        return
    if node.inputs["Normal"].is_linked:
        warnings.append(f"material {name!r}: the Displacement node's Normal is read as unlinked")
    parts = [reader.scalar(node.inputs[k]) for k in ("Height", "Midlevel", "Scale")]
    if all(isinstance(x, Const) for x in parts):
        return  # a constant offset moves the surface and bumps nothing
    offset = MathOp("MULTIPLY", MathOp("SUBTRACT", parts[0], parts[1]), parts[2])
    method = getattr(material, "displacement_method", "BUMP")
    mapping = getattr(getattr(material, "lucent", None), "surface_mapping", "AUTO")
    if mapping == "NONE":
        return
    data.bump_graph = offset
    if mapping == "AUTO":
        mapping = "BUMP" if method == "BUMP" else "POM"
    if mapping == "EMBOSS" and _vertex_diffuse(material):
        warnings.append(
            f"material {name!r}: Emboss lights the diffuse per pixel, and its Shading computes "
            "the diffuse per vertex: drawn as a bump"
        )
        mapping = "BUMP"
    if mapping in PARALLAX_MODES:
        midlevel, scale = parts[1], parts[2]
        if isinstance(midlevel, Const) and isinstance(scale, Const):
            # The relief's range, its Height read as lying in [0, 1] (an image's).
            m, k = float(midlevel.value[0]), float(scale.value[0])
            data.parallax = tuple(sorted(((0.0 - m) * k, (1.0 - m) * k)))
            data.parallax_options = read_parallax_options(
                getattr(material, "lucent", None), mapping
            )
        else:
            warnings.append(
                f"material {name!r}: its Displacement's Midlevel or Scale is linked: its "
                "range is unknown, so it bumps the normal only (no parallax)"
            )
    data.bump = (1.0, 1.0, displacement_filter_width(), node.space == "OBJECT")


def _vertex_diffuse(material) -> bool:
    """Whether the material's Lucent Shading (Flat, Gouraud, Hybrid) lights the diffuse in
    the vertex stage (emboss needs it per pixel)."""
    from ..core.models import SHADING_METHODS

    method = getattr(getattr(material, "lucent", None), "shading_method", "PER_PIXEL")
    return SHADING_METHODS[method].vertex_diffuse if method in SHADING_METHODS else False
