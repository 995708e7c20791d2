"""What a material's Surface output is made of, as Lucent evaluates it: one BSDF (Principled,
Diffuse) or an Emission shader, possibly mixed with a white Transparent BSDF by a Mix Shader.
Cycles weighs the two closures by (1 - Fac, Fac), the factor clamped to [0, 1]
(svm_node_mix_closure), so the mix is the BSDF with a coverage: Fac where the Transparent BSDF
is the first shader, 1 - Fac where it is the second."""

from dataclasses import dataclass

WHITE_TOLERANCE = 1e-6  # a Transparent BSDF's colour counts as white within this


@dataclass(frozen=True)
class Surface:
    node: object = None  # the BSDF or Emission node; None: nothing Lucent evaluates
    coverage: object = None  # the Mix Shader's Fac socket; None: covered everywhere
    transparent_first: bool = False  # the Transparent BSDF is the Mix Shader's first shader


def _linked(socket):
    """The node feeding `socket` through reroutes (None: unlinked)."""
    while socket is not None and socket.is_linked:
        node = socket.links[0].from_node
        if node.type != "REROUTE":
            return node
        socket = node.inputs[0]
    return None


def _is_white_transparent(node) -> bool:
    if node is None or node.type != "BSDF_TRANSPARENT":
        return False
    color = node.inputs["Color"]
    return not color.is_linked and all(
        abs(c - 1.0) <= WHITE_TOLERANCE for c in color.default_value[:3]
    )


def resolve_surface(tree, material, warnings) -> Surface:
    outputs = [n for n in tree.nodes if n.type == "OUTPUT_MATERIAL"]
    active = [n for n in outputs if n.is_active_output] or outputs
    node = _linked(active[0].inputs.get("Surface")) if active else None
    if node is None or node.type != "MIX_SHADER":
        return Surface(node)
    first, second = _linked(node.inputs[1]), _linked(node.inputs[2])
    for transparent, other, transparent_first in ((first, second, True), (second, first, False)):
        if _is_white_transparent(transparent) and other is not None:
            return Surface(other, node.inputs[0], transparent_first)
    warnings.append(
        f"material {material.name!r}: a Mix Shader of "
        f"{first.type if first else 'nothing'} and {second.type if second else 'nothing'} "
        "is not evaluated (only a BSDF with a white Transparent BSDF); using the first shader"
    )
    return Surface(first)
