"""What a material's Surface output is made of, as Lucent evaluates it: one BSDF (Principled,
Diffuse) or an Emission shader, possibly mixed with a white Transparent BSDF by a Mix Shader,
or two BSDFs mixed by a Mix Shader or summed by an Add Shader.
Cycles weighs the two closures by (1 - Fac, Fac), the factor clamped to [0, 1]
(svm_node_mix_closure), so a mix with a Transparent BSDF is the BSDF with a coverage: Fac
where the Transparent BSDF is the first shader, 1 - Fac where it is the second. An Add Shader
weighs both by 1 (svm_node_add_closure)."""

from dataclasses import dataclass

from ..core.material_ir import ClampValue, Const, MathOp

WHITE_TOLERANCE = 1e-6  # a Transparent BSDF's colour counts as white within this


@dataclass(frozen=True)
class Surface:
    node: object = None  # the BSDF or Emission node; None: nothing Lucent evaluates
    coverage: object = None  # the Mix Shader's Fac socket; None: covered everywhere
    transparent_first: bool = False  # the Transparent BSDF is the Mix Shader's first shader
    second: object = None  # a second BSDF node, mixed (mix_factor) or added to `node`
    mix_factor: object = None  # the Mix Shader's Fac socket; None with `second`: an Add Shader


# BSDFs two of which may be mixed or added (each drawn as a Principled closure stack).
MIXABLE = ("BSDF_PRINCIPLED", "BSDF_DIFFUSE", "BSDF_GLOSSY")


def mix_weights(surface, scalar):
    """(weight of the first shader, weight of the second) as material_ir graphs: (1 - Fac,
    Fac) with Fac clamped, or (1, 1) for an Add Shader. `scalar(socket)` reads a socket."""
    if surface.mix_factor is None:
        return Const((1.0,)), Const((1.0,))
    fac = ClampValue(scalar(surface.mix_factor), Const((0.0,)), Const((1.0,)))
    return MathOp("SUBTRACT", Const((1.0,)), fac), fac


def linked_node(socket):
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


def material_output(tree):
    """The tree's active Material Output (the first one where none is active), or None."""
    outputs = [n for n in tree.nodes if n.type == "OUTPUT_MATERIAL"]
    active = [n for n in outputs if n.is_active_output] or outputs
    return active[0] if active else None


def resolve_surface(tree, material, warnings) -> Surface:
    output = material_output(tree)
    node = linked_node(output.inputs.get("Surface")) if output is not None else None
    if node is None or node.type not in ("MIX_SHADER", "ADD_SHADER"):
        return Surface(node)
    shaders = (1, 2) if node.type == "MIX_SHADER" else (0, 1)
    first, second = (linked_node(node.inputs[k]) for k in shaders)
    if node.type == "MIX_SHADER":
        for transparent, other, first_one in ((first, second, True), (second, first, False)):
            if _is_white_transparent(transparent) and other is not None:
                return Surface(other, node.inputs[0], first_one)
    if first is not None and second is not None and {first.type, second.type} <= set(MIXABLE):
        factor = node.inputs[0] if node.type == "MIX_SHADER" else None
        return Surface(first, second=second, mix_factor=factor)
    warnings.append(
        f"material {material.name!r}: a {node.bl_label or node.type} of "
        f"{first.type if first else 'nothing'} and {second.type if second else 'nothing'} "
        "is not evaluated (two Principled, Diffuse or Glossy BSDFs, or a BSDF with a white "
        "Transparent BSDF); using the first shader"
    )
    return Surface(first)
