"""Whether a frame's glossy lobes integrate over its lights' discs (shaders/lighting/lights.glsl
light_disc_direction): only where some light's angular radius reaches LIGHT_DISC_MIN_RATIO of
the narrowest glossy lobe a visible material has. Otherwise every light is lit from its
centre, and the surface shaders keep their unrolled light list (with the quadrature compiled
in, they loop over the lights instead: unrolled, each light inlined the quadrature's lobes and
the compile time grew twelvefold on llvmpipe)."""

import numpy as np

from ..reference.guards import load_defines
from .scene_data import light_size
from .shadows.map_plan import world_boxes

LIGHT_DISC_MIN_RATIO = load_defines("lights.glsl", prefix="LUCENT_LIGHT_DISC")[
    "LUCENT_LIGHT_DISC_MIN_RATIO"
]


def narrowest_alpha(materials) -> float:
    """The smallest GGX alpha of the materials' glossy lobes (0 where a graph sets the
    roughness per pixel: it may be anything)."""
    alpha = np.inf
    for material in materials:
        p = getattr(material, "principled", None)
        if p is None:
            continue
        graphs = material.roughness_graph is not None or any(
            name == "coat_roughness" for name, _g in material.input_graphs
        )
        if graphs:
            return 0.0
        alpha = min(alpha, float(np.clip(p.roughness, 0.0, 1.0)) ** 2)
        if p.coat_weight > 0.0:
            alpha = min(alpha, float(np.clip(p.coat_roughness, 0.0, 1.0)) ** 2)
        if material.second is not None:
            alpha = min(alpha, narrowest_alpha([material.second]))
    return float(alpha)


def _distance_to_boxes(point, lows, highs) -> float:
    gap = np.maximum(np.maximum(lows - point, point - highs), 0.0)
    return float(np.sqrt((gap * gap).sum(axis=1)).min()) if len(gap) else np.inf


def needs_light_discs(snapshot, seen) -> bool:
    """Whether a sized light looks big enough, from the nearest visible object, against the
    narrowest visible glossy lobe."""
    sized = [light for light in snapshot.lights if light_size(light) > 0.0]
    indices = np.flatnonzero(seen)
    if not sized or not len(indices):
        return False
    instances = [snapshot.instances[i] for i in indices]
    keys = {key for inst in instances for key in inst.materials if key is not None}
    alpha = narrowest_alpha(snapshot.materials[k] for k in keys if k in snapshot.materials)
    if not np.isfinite(alpha):
        return False  # no glossy lobe in sight
    boxes = world_boxes(snapshot, indices)  # (n, 8, 3) corners
    lows, highs = boxes.min(axis=1), boxes.max(axis=1)
    for light in sized:
        angular = light_size(light)
        if light.kind != "SUN":
            angular /= max(_distance_to_boxes(np.asarray(light.position), lows, highs), 1e-6)
        if angular >= LIGHT_DISC_MIN_RATIO * alpha:
            return True
    return False
