"""The world as constant ambient radiance: the Background node's colour times strength."""

import numpy as np


def world_radiance(world, warnings) -> np.ndarray:
    if world is None:
        return np.zeros(3)
    tree = world.node_tree if getattr(world, "use_nodes", True) else None
    if tree is not None:
        outputs = [n for n in tree.nodes if n.type == "OUTPUT_WORLD"]
        active = [n for n in outputs if n.is_active_output] or outputs
        surface = active[0].inputs.get("Surface") if active else None
        if surface is not None and surface.is_linked:
            node = surface.links[0].from_node
            if node.type == "BACKGROUND":
                color, strength = node.inputs["Color"], node.inputs["Strength"]
                if color.is_linked or strength.is_linked:
                    warnings.append("world: linked Background inputs are read as their values")
                return np.array(color.default_value[:3]) * strength.default_value
            warnings.append(f"world: {node.type} node read as the world colour")
        elif surface is not None:
            return np.zeros(3)
    return np.array(world.color[:3], dtype=np.float64)
