"""The GPU side of the sky maps (sky_plan.py): each direction's depth map, drawn by the shadow
maps' caster pass into a layer of the sky atlas and kept while no caster changes; and the
shares of the world's light the occlusion pass weighs the directions by."""

import numpy as np

from ...reference.world_light import texel_directions, texel_solid_angles
from ..material_ir import LUMA_COEFFICIENTS
from ..shadows.map_pass import ShadowMapPass
from .sky_plan import SKY_ATLAS


class SkyMapPass(ShadowMapPass):
    kind = "sky_map"
    target = SKY_ATLAS

    def layout(self, ctx):
        return ctx.frame.sky


def sky_shares(directions, radiance) -> np.ndarray:
    """Each direction's share of the world's light: the light (luminance times solid angle) of
    the texels of `radiance` (the bake averaged down: a direction's cell of ~0.2 sr holds ~130
    of its texels) nearest to it; equal cells' areas where the world is a constant (None)."""
    if radiance is None:
        return np.full(len(directions), 1.0 / len(directions))
    height, width = radiance.shape[:2]
    light = (radiance[..., :3] @ np.asarray(LUMA_COEFFICIENTS)) * texel_solid_angles(width, height)
    nearest = np.argmax(texel_directions(width, height).reshape(-1, 3) @ directions.T, axis=1)
    shares = np.bincount(nearest, weights=light.ravel(), minlength=len(directions))
    total = shares.sum()
    return shares / total if total > 0.0 else np.full(len(directions), 1.0 / len(directions))
