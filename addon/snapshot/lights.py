"""Blender lights to LightData in radiometric units."""

import numpy as np

from ..core.light_units import radiometric_intensity, spot_cone
from ..core.scene_data import LightData


def extract_light(light, matrix_world, name="") -> LightData | None:
    m = np.array(matrix_world, dtype=np.float64)
    axis = -m[:3, 2]
    length = np.linalg.norm(axis)
    if length == 0.0 or light.type not in ("POINT", "SUN", "SPOT", "AREA"):
        return None
    exposure = float(getattr(light, "exposure", 0.0))
    data = LightData(
        kind=light.type,
        position=m[:3, 3].copy(),
        axis=axis / length,
        intensity=radiometric_intensity(light.type, light.color, light.energy, exposure),
        radius=float(getattr(light, "shadow_soft_size", 0.0)),
        casts_shadow=bool(light.use_shadow),
        name=name,
    )
    if light.type == "SPOT":
        data.spot_cos_half, data.spot_smooth = spot_cone(light.spot_size, light.spot_blend)
    return data
