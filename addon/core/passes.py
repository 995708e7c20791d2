"""The render passes Lucent writes besides Combined (issue 13), as Blender names them: each
view layer flag, its pass's name (Blender 5.0 names some passes by their UI names, 4.x by
short ones), channels and type, and how the data passes are derived. Pure Python.

- Depth: the Z pass at pixel centres (surface_plan.plan_camera_depth).
- Normal, Position, Object Index, Material Index: one data pass at pixel centres
  (data_plan.py): the side of the surface the camera sees, its world position and the
  object's and material's Pass Index, as Cycles' first hit writes them.
- Vector (vector_pass.py), Blender's: in pixels, y up, where a surface point was a frame
  before minus where it is (xy) and where it is minus where it will be a frame after (zw),
  from the scene evaluated at those frames.
- Mist: from Position on the CPU as Cycles computes it (film/data_passes.h): the distance
  from the camera (along its axis for an orthographic one) mapped by the world's Mist Pass
  start, depth and falloff; 1 where nothing is hit.
- Diffuse Color (the diffuse closure's weight as the layers above leave it), Emission (the
  emitted radiance), Diffuse Direct (the light the diffuse part reflects per unit of its
  colour: Diffuse Direct x Diffuse Color is its share of Combined), Glossy Color (Cycles'
  albedo estimate of the glossy closures) and Glossy Direct (the glossy light over it):
  those asked for, written by the first AA sample's surfaces beside their colour
  (surface_plan.material_pass_target).
- Shadow (EEVEE's; Cycles has none): the share of the direct light the lights' shadows let
  through, the diffuse light with shadows over the same without, per channel, averaged over
  the three (EEVEE's eevee_deferred_light_frag.glsl); 1 where nothing is hit. Written beside
  the colour as the material passes are.
- Environment: the world where camera rays see it and nothing is in front of it (with a
  transparent film too, as Cycles'), drawn under the data pass's surfaces.
- Ambient Occlusion: the world occlusion's visibility within the world's AO Distance
  (core/world/occlusion_plan.py: the one the world light uses where World > Ambient
  Occlusion is on, else GTAO for the pass alone), 0 where nothing is hit.

A pass nobody asked for is not drawn (no data pass without one of them)."""

from dataclasses import dataclass

import numpy as np

from .limits import FRAMEBUFFER_COLORS_MAX
from .surface.data_plan import DATA_ENVIRONMENT, DATA_NORMAL, DATA_POSITION
from .surface.surface_plan import material_pass_target
from .world.occlusion_plan import WORLD_OCCLUSION


@dataclass(frozen=True)
class RenderPass:
    key: str  # Lucent's name for it
    flag: str  # the ViewLayer property that asks for it
    name: str  # Blender 5.0's name
    legacy_name: str  # Blender 4.x's
    channels: int
    chan_id: str
    kind: str  # register_pass's type: "VALUE", "VECTOR" or "COLOR"

    def blender_name(self, version: tuple) -> str:
        return self.name if tuple(version) >= (5, 0, 0) else self.legacy_name


RENDER_PASSES = (
    RenderPass("depth", "use_pass_z", "Depth", "Depth", 1, "Z", "VALUE"),
    RenderPass("mist", "use_pass_mist", "Mist", "Mist", 1, "Z", "VALUE"),
    RenderPass("normal", "use_pass_normal", "Normal", "Normal", 3, "XYZ", "VECTOR"),
    RenderPass("position", "use_pass_position", "Position", "Position", 3, "XYZ", "VECTOR"),
    RenderPass("object_index", "use_pass_object_index", "Object Index", "IndexOB", 1, "X", "VALUE"),
    RenderPass(
        "material_index", "use_pass_material_index", "Material Index", "IndexMA", 1, "X", "VALUE"
    ),
    RenderPass("vector", "use_pass_vector", "Vector", "Vector", 4, "XYZW", "VECTOR"),
    RenderPass("environment", "use_pass_environment", "Environment", "Env", 3, "RGB", "COLOR"),
    RenderPass(
        "diffuse_color", "use_pass_diffuse_color", "Diffuse Color", "DiffCol", 3, "RGB", "COLOR"
    ),
    RenderPass("emission", "use_pass_emit", "Emission", "Emit", 3, "RGB", "COLOR"),
    RenderPass(
        "diffuse_direct",
        "use_pass_diffuse_direct",
        "Diffuse Direct",
        "DiffDir",
        3,
        "RGB",
        "COLOR",
    ),
    RenderPass(
        "glossy_color", "use_pass_glossy_color", "Glossy Color", "GlossCol", 3, "RGB", "COLOR"
    ),
    RenderPass(
        "glossy_direct", "use_pass_glossy_direct", "Glossy Direct", "GlossDir", 3, "RGB", "COLOR"
    ),
    RenderPass("shadow", "use_pass_shadow", "Shadow", "Shadow", 3, "RGB", "COLOR"),
    RenderPass(
        "ambient_occlusion",
        "use_pass_ambient_occlusion",
        "Ambient Occlusion",
        "AO",
        3,
        "RGB",
        "COLOR",
    ),
)
# The passes the surfaces write beside their colour, in the order of their fragment outputs
# (variant.py fragment_outputs; surface_plan.material_pass_target): those asked for.
MATERIAL_PASS_ORDER = (
    "diffuse_color",
    "emission",
    "diffuse_direct",
    "glossy_color",
    "glossy_direct",
    "shadow",
)
# The passes drawn at pixel centres (data_plan.py); Mist reads Position.
DATA_PASS_KEYS = (
    "normal",
    "position",
    "object_index",
    "material_index",
    "mist",
    "vector",
    "environment",
    "ambient_occlusion",
    *MATERIAL_PASS_ORDER,
)
MATERIAL_PASS_KEYS = set(MATERIAL_PASS_ORDER)


def written_material_passes(keys) -> tuple:
    """The material passes among `keys` that the surfaces write: as many as a framebuffer
    takes beside the colour (limits.FRAMEBUFFER_COLORS_MAX), in MATERIAL_PASS_ORDER."""
    return tuple(k for k in MATERIAL_PASS_ORDER if k in keys)[: FRAMEBUFFER_COLORS_MAX - 1]


# Blender's Mist falloff as Cycles' exponent (blender/sync.cpp).
MIST_FALLOFF = {"QUADRATIC": 2.0, "LINEAR": 1.0, "INVERSE_QUADRATIC": 0.5}


@dataclass(frozen=True)
class MistOptions:
    start: float
    depth: float
    falloff: float  # the exponent (MIST_FALLOFF)


def requested_passes(view_layer) -> tuple:
    """The keys of the passes `view_layer` asks for, in RENDER_PASSES order."""
    return tuple(p.key for p in RENDER_PASSES if getattr(view_layer, p.flag, False))


def mist_values(position, hit, camera_to_world, orthographic: bool, mist: MistOptions):
    """Cycles' Mist pass from the world positions at pixel centres ((h, w, 3)) and where they
    hit a surface ((h, w) bool): 0 at the start, 1 at start + depth and where nothing is hit."""
    camera_to_world = np.asarray(camera_to_world, np.float64)
    offset = np.asarray(position, np.float64) - camera_to_world[:3, 3]
    if orthographic:
        distance = np.abs(offset @ camera_to_world[:3, 2])
    else:
        distance = np.linalg.norm(offset, axis=-1)
    inverse_depth = 1.0 / mist.depth if mist.depth > 0.0 else 0.0
    value = np.clip((distance - mist.start) * inverse_depth, 0.0, 1.0)
    if mist.falloff == 2.0:
        value = value * value
    elif mist.falloff == 0.5:
        value = np.sqrt(value)
    elif mist.falloff != 1.0:
        value = value**mist.falloff
    return np.where(hit, value, 1.0).astype(np.float32)


def data_pass_images(keys, targets, camera_to_world, orthographic, mist) -> dict:
    """{key: image} of the data passes `keys` from the data passes' targets ({target name:
    (h, w, channels)}, surface/data_plan.py: normal and object index, position and material
    index, the environment and the occlusion's visibility where asked)."""
    normal, position = targets[DATA_NORMAL], targets[DATA_POSITION]
    hit = np.any(normal[..., :3] != 0.0, axis=-1)
    images = {
        "normal": normal[..., :3],
        "position": position[..., :3],
        "object_index": normal[..., 3],
        "material_index": position[..., 3],
    }
    if "environment" in keys:
        images["environment"] = targets[DATA_ENVIRONMENT][..., :3]
    if "ambient_occlusion" in keys:  # the world occlusion's visibility, grey as Cycles'
        visibility = targets.get(WORLD_OCCLUSION)
        visibility = np.zeros(hit.shape) if visibility is None else visibility[..., 0]
        grey = np.where(hit, visibility, 0.0)
        images["ambient_occlusion"] = np.repeat(grey[..., None], 3, axis=-1)
    for key in written_material_passes(keys):
        images[key] = targets[material_pass_target(key)][..., :3]
    if "shadow" in images:  # 1 where no surface wrote it (its alpha is 1 where one did)
        written = targets[material_pass_target("shadow")][..., 3] > 0.0
        images["shadow"] = np.where(written[..., None], images["shadow"], 1.0)
    if "mist" in keys:
        images["mist"] = mist_values(position[..., :3], hit, camera_to_world, orthographic, mist)
    return {key: np.ascontiguousarray(images[key], np.float32) for key in keys if key in images}
