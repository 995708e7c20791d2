"""Bright suns inside the world, taken out of its maps as directional lights with shadows
(pure NumPy, float64).

Blender's `world.sun_threshold` (EEVEE's World > Sun panel) says where: a texel of the bake
whose brightest channel passes it is clamped to it, and the excess of its region becomes a
sun light; `world.sun_angle` is the light's angular diameter and `world.use_sun_shadow`
whether it casts shadows. EEVEE gathers the excess of every texel into one sun at their mean
direction; here each connected region is its own light: the brightest texel's (the sun),
then, up to World > Sun > Lights (scene.lucent.world_suns, default 4), further compact ones
(a lamp, the moon), brightest first. What is not taken out stays in the maps where it is.

A light is exact for diffuse surfaces that see its whole region: a surface of normal n
receives sum(L_excess (n.l) dw) = n . S with S = sum(L_excess l dw) per channel, which is a
directional light along S of irradiance |S|. The maps keep the clamped rest, so the world's
total light is unchanged.
"""

from dataclasses import dataclass

import numpy as np

from ...reference.world_light import equirectangular_to_direction, texel_solid_angles
from ..material_ir import LUMA_COEFFICIENTS


@dataclass
class WorldSun:
    direction: np.ndarray  # (3,) unit, towards the sun
    irradiance: np.ndarray  # (3,) W/m^2 on a surface facing it (LightData.intensity of a sun)
    solid_angle: float  # sr the region covers
    spread: float  # radians, the excess-weighted RMS angle of the region from `direction`
    texels: int  # bake texels in the region
    power: np.ndarray  # (3,) sum of the excess L dw (the light it takes out of the maps)


# A light along S is kept only for a region concentrated within a cap of this half-angle
# (MIN_CONCENTRATION below: a uniform cap of half-angle a has a mean cosine (1 + cos a) / 2,
# >= 0.95), so a flood fill that reaches twice that far from its seed has found light too broad
# to be a sun and stops there.
CAP_HALF_ANGLE = float(np.arccos(0.9))


def _dilate(region) -> np.ndarray:
    """`region` grown by one texel (8 neighbours), within its own array."""
    rows = region.copy()
    rows[1:] |= region[:-1]
    rows[:-1] |= region[1:]
    grown = rows.copy()
    grown[:, 1:] |= rows[:, :-1]
    grown[:, :-1] |= rows[:, 1:]
    return grown


def connected_region(mask, seed, max_steps=None) -> tuple:
    """(the texels of `mask` connected to `seed` (row, column; 8 neighbours, across the
    longitude seam), whether the fill closed): it stops, open, `max_steps` texels from the
    seed. The map is turned so the seed's column is the middle one and the fill works in the
    region's bounding box grown a texel at a time: a compact region costs next to nothing."""
    height, width = mask.shape
    shift = width // 2 - seed[1]
    turned = np.roll(mask, shift, axis=1)
    region = np.zeros_like(mask)
    row, column = seed[0], width // 2
    region[row, column] = True
    lo, hi = (row, column), (row + 1, column + 1)
    closed, steps = False, 0
    while max_steps is None or steps < max_steps:
        r0, c0 = max(lo[0] - 1, 0), max(lo[1] - 1, 0)
        r1, c1 = min(hi[0] + 1, height), min(hi[1] + 1, width)
        window = region[r0:r1, c0:c1]
        grown = _dilate(window) & turned[r0:r1, c0:c1]
        if np.array_equal(grown, window):
            closed = True
            break
        region[r0:r1, c0:c1] = grown
        lo, hi, steps = (r0, c0), (r1, c1), steps + 1
    return np.roll(region, -shift, axis=1), closed


# Past the brightest texel's region (the sun), a region becomes a light only if its excess
# lies within this RMS angle of its direction: broader light (a softbox, a bright stretch of sky) is what the maps
# represent well, and as a small sun it put a sharp highlight on the coated sphere of
# docs/WORLD.md where Cycles has a broad one (courtyard: 3.1 % -> 30 % with four lights).
COMPACT_SPREAD = np.radians(1.0)
# Any region, the first too, becomes a light only if its excess carries this share of the
# world's whole light (sum of L dw): a lamp one texel wide would cost a light (its shadows)
# for no visible light (the courtyard HDRI's brightest region holds 0.1 %).
MIN_SHARE = 0.01
# ... and only if its light is concentrated: |S| over its excess (the mean cosine of its texels
# to its direction, luminance-weighted) at least this, a cap of up to ~26 degrees. A light
# along S is exact only for surfaces that see the whole region; a broad one (a bright
# hemisphere, a whole sky past a low threshold) would lose the light of every surface that
# sees part of it, so it stays in the maps.
MIN_CONCENTRATION = 0.95
# Regions looked at for `count` lights, at most (each costs a flood fill of the map).
CANDIDATES_PER_SUN = 4


def extract_suns(radiance, threshold: float, count: int = 1):
    """([WorldSun], the radiance with their excess taken out) for an equirectangular bake
    (H, W, >=3), rows bottom-up (reference/world_light.py's layout): the region of the
    brightest texel above `threshold`, then up to `count` - 1 compact ones, brightest
    first."""
    rgb = np.asarray(radiance, np.float64)[..., :3]
    if threshold <= 0.0 or count < 1:
        return [], rgb
    peak = rgb.max(axis=-1)
    above = peak > threshold
    height, width = peak.shape
    row_omega = texel_solid_angles(width, height)[:, 0]
    whole = float(((rgb @ np.asarray(LUMA_COEFFICIENTS)) * row_omega[:, None]).sum())
    max_steps = int(np.ceil(2.0 * CAP_HALF_ANGLE / np.pi * height))  # rows span pi
    suns, clamped = [], rgb.copy()
    for candidate in range(count * CANDIDATES_PER_SUN):
        if len(suns) >= count or not above.any():
            break
        seed = np.unravel_index(np.argmax(np.where(above, peak, -1.0)), peak.shape)
        region, closed = connected_region(above, seed, max_steps)
        above &= ~region
        if not closed:
            # Broad light past the threshold: the maps keep it, and the search ends (the rest
            # of such a world is as bright; a capped fill costs ~50 ms at 1024 x 512).
            break
        rows, columns = np.nonzero(region)
        dirs = equirectangular_to_direction((columns + 0.5) / width, (rows + 0.5) / height)
        sun = _region_sun(rgb[rows, columns], threshold, row_omega[rows], dirs)
        if sun is None or not _worth_a_light(sun, whole, brightest=candidate == 0):
            continue
        # Each texel keeps its colour, scaled so its brightest channel is the threshold.
        clamped[rows, columns] *= (threshold / peak[rows, columns])[:, None]
        suns.append(sun)
    return suns, clamped


def _worth_a_light(sun, whole, brightest) -> bool:
    power = float(sun.power @ np.asarray(LUMA_COEFFICIENTS))
    share = power / max(whole, 1e-30)
    concentration = float(sun.irradiance @ np.asarray(LUMA_COEFFICIENTS)) / max(power, 1e-30)
    compact = brightest or sun.spread <= COMPACT_SPREAD
    return share >= MIN_SHARE and concentration >= MIN_CONCENTRATION and compact


def _region_sun(rgb, threshold, omega, dirs):
    peak = rgb.max(axis=-1)
    excess = rgb * (1.0 - threshold / peak)[:, None]
    weight = (excess @ np.asarray(LUMA_COEFFICIENTS)) * omega
    mean = weight @ dirs
    length = float(np.linalg.norm(mean))
    if not length > 0.0:
        return None
    direction = mean / length
    # Per channel, the component of S along the light: exact for the surfaces facing it.
    irradiance = ((excess * omega[:, None]).T @ dirs) @ direction
    angles = np.arccos(np.clip(dirs @ direction, -1.0, 1.0))
    spread = float(np.sqrt(weight @ angles**2 / weight.sum()))
    power = (excess * omega[:, None]).sum(axis=0)
    return WorldSun(
        direction, np.maximum(irradiance, 0.0), float(omega.sum()), spread, len(dirs), power
    )
