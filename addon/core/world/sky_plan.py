"""Sky maps (World > Ambient Occlusion, method Sky Maps; pure: planning reads it, sky_pass.py
renders it): the world light's visibility from orthographic depth maps of the whole scene
along fixed directions, instead of the frame's depth (GTAO, occlusion_frag.glsl). They see
what the camera does not (the ground under a sphere, the back of an object, what is off
screen), so the visibility is that of the scene's geometry, as Cycles' world rays see it,
up to the directions' count and the maps' texels.

The directions are a Fibonacci sphere; each map is fit to the bounds of every instance (the
camera's moves change nothing), one layer of an R32F array (the shadow atlas's format and caster pass),
kept between frames while no caster changes (ShadowMapPass's signature).
"""

from dataclasses import dataclass, field

import numpy as np

from ..graph.frame_graph import TargetSpec
from ..limits import SKY_DIRECTIONS
from ..shadows.map_plan import ShadowLayer, ShadowMapNode, look_at, orthographic, world_boxes

SKY_ATLAS = "sky_atlas"
# limits.SKY_DIRECTIONS (64) over the sphere, about 32 above any surface (its visibility in
# steps of ~3 % before the maps' filtering), at 512 x 512 texels each (64 MB); docs/WORLD.md
# "Occlusion".
SKY_MAP_SIZE = 512


def sky_directions(count: int = SKY_DIRECTIONS) -> np.ndarray:
    """(count, 3) unit directions towards the sky, a Fibonacci sphere (equal areas)."""
    k = np.arange(count) + 0.5
    z = 1.0 - 2.0 * k / count
    phi = np.pi * (1.0 + 5.0**0.5) * k
    r = np.sqrt(np.maximum(1.0 - z * z, 0.0))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)


@dataclass
class SkyLayout:
    size: int
    directions: np.ndarray  # (layers, 3) towards the sky, one per layer
    layers: list = field(default_factory=list)  # [ShadowLayer], one per direction
    skipped_faces: dict = field(default_factory=dict)  # none (ShadowMapPass reads it)
    page_size: int = SKY_MAP_SIZE  # a map a page (ShadowMapPass reads it)

    @property
    def pages(self) -> int:
        return len(self.layers)


def plan_sky(snapshot) -> SkyLayout | None:
    """The maps' layout over every instance's bounds (not only those in view: the maps do not
    change as the camera moves), None where nothing casts shadows."""
    casters = tuple(i for i, inst in enumerate(snapshot.instances) if inst.casts_shadow)
    if not casters:
        return None
    points = world_boxes(snapshot, range(len(snapshot.instances))).reshape(-1, 3)
    directions = sky_directions()
    layout = SkyLayout(SKY_MAP_SIZE, directions)
    for k, towards_sky in enumerate(directions):
        axis = -towards_sky  # the world's light travels along it
        view = look_at(np.zeros(3), axis, (0.0, 0.0, 1.0))
        local = points @ view[:3, :3].T
        lo, hi = local.min(axis=0), local.max(axis=0)
        pad = 1e-3 * float(np.max(hi[:2] - lo[:2])) + 1e-6
        # The view looks along -z: distances are -z.
        projection = orthographic(
            lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad, -hi[2] - pad, -lo[2] + pad
        )
        extent = float(np.max(hi[:2] - lo[:2])) + 2.0 * pad
        layout.layers.append(
            ShadowLayer(
                k,
                projection @ view,
                np.zeros(3),
                axis,
                False,
                extent / SKY_MAP_SIZE,
                casters,
                tile=(k, 0, 0, SKY_MAP_SIZE),  # a page of its own
            )
        )
    return layout


@dataclass(frozen=True, kw_only=True)
class SkyMapNode(ShadowMapNode):
    kind = "sky_map"


def plan_sky_maps(graph, frame):
    """One node per direction, into the persistent sky atlas (before the occlusion node)."""
    graph.declare(SKY_ATLAS, TargetSpec("R32F", persistent=True))
    for index in range(len(frame.sky.layers)):
        graph.add(
            SkyMapNode(name=f"sky[{index}]", writes=(SKY_ATLAS,), layer=index, empty_face=False)
        )
