"""Shader AOVs (issue 13): the view layer's AOVs (View Layer → Shader AOV), each written by
the AOV Output nodes of that name in the frame's materials, as Cycles writes them: a colour
AOV the node's Color, a value AOV its Value, 0 where the surface seen has no such node and
where nothing is hit. The first AA sample's surfaces write them beside their colour, as they
write Diffuse Color and Emission (surface_plan.py), one more target each. Pure Python."""

from dataclasses import dataclass

import numpy as np

from .limits import FRAMEBUFFER_COLORS_MAX
from .passes import written_material_passes
from .surface.surface_plan import aov_target


@dataclass(frozen=True)
class ShaderAov:
    name: str
    is_color: bool  # COLOR: RGBA, the node's Color; VALUE: one channel, its Value


def requested_aovs(view_layer) -> tuple:
    """The view layer's valid AOVs (a name clashing with a pass is not), in its order."""
    return tuple(
        ShaderAov(aov.name, aov.type == "COLOR")
        for aov in getattr(view_layer, "aovs", ())
        if getattr(aov, "is_valid", True) and aov.name
    )


def written_aovs(aovs, pass_keys) -> tuple:
    """The AOVs the first sample's draw writes: as many as the framebuffer takes beside its
    colour and the material passes among `pass_keys` (the passes asked for: Diffuse Color,
    ...)."""
    material_passes = len(written_material_passes(pass_keys))
    return tuple(aovs[: max(FRAMEBUFFER_COLORS_MAX - 1 - material_passes, 0)])


def material_aov_graphs(material, aovs) -> tuple:
    """Per frame AOV, the graph `material` writes to it (None: none, it reads 0): the first
    AOV Output node of its name, its Color or Value by the AOV's type."""
    graphs = []
    for aov in aovs:
        found = next((g for g in material.aov_graphs if g[0] == aov.name), None)
        graphs.append(None if found is None else found[1] if aov.is_color else found[2])
    return tuple(graphs)


def aov_images(targets, aovs, rect) -> dict:
    """{AOV name: image} from the AOV targets' images ({target: (h, w, 4)}): RGBA for a
    colour AOV (alpha 1 where a surface wrote it), the first channel for a value AOV; zeros
    where the frame drew nothing (and so planned no target)."""
    images = {}
    for index, aov in enumerate(aovs):
        image = targets.get(aov_target(index))
        if image is None:
            image = np.zeros((rect[3], rect[2], 4), np.float32)
        image = image if aov.is_color else image[..., 0]
        images[aov.name] = np.ascontiguousarray(image, np.float32)
    return images
