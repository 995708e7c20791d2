"""Blender lights to LightData in radiometric units."""

import math

import numpy as np

from ..core.light_units import radiometric_intensity, spot_cone
from ..core.scene_data import LightData


def _emitter(light, rotation, scale) -> dict:
    """An area light's emitter as Cycles sees it: its local x and y scaled, half its size each
    way, and its shape (LightData.half_x, half_y, ellipse; LightData.area follows from them)."""
    size_y = light.size_y if light.shape in ("RECTANGLE", "ELLIPSE") else light.size
    return {
        "half_x": rotation[:, 0] * (0.5 * light.size * scale[0]),
        "half_y": rotation[:, 1] * (0.5 * size_y * scale[1]),
        "ellipse": light.shape in ("DISK", "ELLIPSE"),
    }


def extract_light(light, matrix_world, name="") -> LightData | None:
    m = np.array(matrix_world, dtype=np.float64)
    frame = m[:3, :3]
    scale = np.linalg.norm(frame, axis=0)
    if light.type not in ("POINT", "SUN", "SPOT", "AREA") or np.any(scale == 0.0):
        return None
    rotation = frame / scale
    exposure = float(getattr(light, "exposure", 0.0))
    emitter = _emitter(light, rotation, scale) if light.type == "AREA" else {}
    radius = float(getattr(light, "shadow_soft_size", 0.0))
    soft = light.type in ("POINT", "SPOT") and getattr(light, "use_soft_falloff", True)
    data = LightData(
        kind=light.type,
        position=m[:3, 3].copy(),
        axis=-rotation[:, 2],
        intensity=np.zeros(3),
        radius=radius,
        soft_radius_sq=radius * radius if soft else 0.0,
        casts_shadow=bool(light.use_shadow),
        name=name,
        **emitter,
    )
    unnormalized = 1.0
    if emitter:
        data.radius = math.sqrt(data.area / math.pi)  # PCSS and the glossy test: the equal disc
        if not getattr(light, "normalize", True):
            unnormalized = data.area
    data.intensity = radiometric_intensity(
        light.type, light.color, light.energy, exposure, unnormalized
    )
    if light.type != "SUN" and getattr(light, "use_custom_distance", False):
        data.cutoff_distance = max(float(light.cutoff_distance), 0.0)
    if light.type == "SUN":
        data.angular_radius = math.tan(0.5 * float(getattr(light, "angle", 0.0)))
    if light.type == "SPOT":
        data.spot_cos_half, data.spot_smooth = spot_cone(light.spot_size, light.spot_blend)
        data.spot_frame = rotation.T / scale[:, None]
    return data
