"""The world to WorldData: its node tree's radiance as a material_ir colour of the direction
(Background or Emission Color times Strength, Mix and Add Shaders of them, through the
material node reader: Environment Texture, Mapping, Texture Coordinate Generated / Object,
colour nodes), or a constant where nothing in it varies with the direction."""

import numpy as np

from ..core.material_ir import Const, Mix, VectorMath, children, world_readable
from ..core.scene_data import WorldData
from .node_graph import GraphReader
from .surface_nodes import linked_node

_BLACK = Const((0.0, 0.0, 0.0))
# Shader nodes a world tree may emit light with (Cycles treats an Emission as a Background).
_EMITTERS = ("BACKGROUND", "EMISSION")


def extract_world(world, textures, warnings) -> WorldData:
    if world is None:
        return WorldData(color=np.zeros(3))
    visibility = getattr(world, "cycles_visibility", None)
    camera = bool(getattr(visibility, "camera", True))
    tree = world.node_tree if getattr(world, "use_nodes", True) else None
    if tree is None:
        return WorldData(color=np.array(world.color[:3], np.float64), camera_visible=camera)
    outputs = [n for n in tree.nodes if n.type == "OUTPUT_WORLD"]
    active = [n for n in outputs if n.is_active_output] or outputs
    surface = active[0].inputs.get("Surface") if active else None
    if surface is None or not surface.is_linked:
        return WorldData(color=np.zeros(3), camera_visible=camera)
    reader = GraphReader(world, textures, warnings, owner="world")
    graph = _fold(_shader(reader, surface, warnings))
    reader.finish()
    if not world_readable(graph):
        warnings.append(
            f"world {world.name!r}: a node reads surface data (UV, normal, view); "
            "drawn with its unlinked values"
        )
        graph = _fold(_constant_shader(surface))
    if isinstance(graph, Const):
        return WorldData(color=np.array(graph.value[:3], np.float64), camera_visible=camera)
    return WorldData(
        color=np.zeros(3),
        graph=graph,
        texture_slots=tuple(reader.slots),
        camera_visible=camera,
        sun_threshold=max(float(getattr(world, "sun_threshold", 0.0)), 0.0),
        sun_angle=float(getattr(world, "sun_angle", 0.0)),
        sun_shadow=bool(getattr(world, "use_sun_shadow", True)),
    )


def _shader(reader, socket, warnings):
    """The radiance a shader socket emits, as a colour expression (None: nothing)."""
    node = linked_node(socket)
    if node is None:
        return None
    if node.type in _EMITTERS:
        color = reader.color(node.inputs["Color"])
        strength = reader.scalar(node.inputs["Strength"])
        return VectorMath("SCALE", color, _BLACK, strength)
    if node.type == "MIX_SHADER":
        fac = reader.scalar(node.inputs[0])
        a = _shader(reader, node.inputs[1], warnings) or _BLACK
        b = _shader(reader, node.inputs[2], warnings) or _BLACK
        return Mix("MIX", fac, a, b)
    if node.type == "ADD_SHADER":
        a = _shader(reader, node.inputs[0], warnings) or _BLACK
        b = _shader(reader, node.inputs[1], warnings) or _BLACK
        return VectorMath("ADD", a, b, Const((1.0,)))
    warnings.append(f"world: a {node.type} node emits nothing here (drawn black)")
    return None


def _constant_shader(socket):
    """The shader socket's radiance from the unlinked values alone."""
    node = linked_node(socket)
    if node is not None and node.type in _EMITTERS:
        color = Const(tuple(node.inputs["Color"].default_value[:3]))
        return VectorMath(
            "SCALE", color, _BLACK, Const((float(node.inputs["Strength"].default_value),))
        )
    return None


def _fold(expr):
    """`expr` with the Mix / Add / Scale of constants this module builds computed (a world
    that does not vary with the direction is a constant, lit without maps)."""
    if expr is None:
        return _BLACK
    if isinstance(expr, Const) or not all(_constant(c) for c in children(expr)):
        return expr
    if isinstance(expr, VectorMath) and expr.op in ("SCALE", "ADD"):
        a, b = (_rgb(_fold(x)) for x in (expr.a, expr.b))
        if expr.op == "ADD":
            return Const(tuple(a + b))
        return Const(tuple(a * _fold(expr.scale).value[0]))
    if isinstance(expr, Mix) and expr.blend == "MIX":
        t = float(np.clip(_fold(expr.factor).value[0], 0.0, 1.0))
        a, b = (_rgb(_fold(x)) for x in (expr.a, expr.b))
        return Const(tuple(a * (1.0 - t) + b * t))
    return expr


def _constant(expr) -> bool:
    return isinstance(expr, Const) or (
        isinstance(expr, VectorMath | Mix) and all(_constant(c) for c in children(expr))
    )


def _rgb(const) -> np.ndarray:
    value = np.asarray(const.value, np.float64)
    return np.repeat(value, 3) if value.size == 1 else value[:3]
