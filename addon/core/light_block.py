"""The lights of a frame packed into one std140 uniform block (see shaders/lights.glsl)."""

import numpy as np

MAX_LIGHTS = 64
KIND_CODES = {"POINT": 0, "SUN": 1, "SPOT": 2, "AREA": 3}
_FIELDS = ("position_kind", "axis", "intensity", "shape", "spot_x", "spot_y", "spot_z")

TYPEDEF = (
    "struct LightBlock {\n"
    + "".join(f"  vec4 {name}[{MAX_LIGHTS}];\n" for name in _FIELDS)
    + "  vec4 ambient_count;\n};\n"
)


def pack_lights(lights, ambient) -> np.ndarray:
    """float32 array laid out as LightBlock: the vec4 arrays, then ambient rgb + count."""
    if len(lights) > MAX_LIGHTS:
        raise ValueError(f"{len(lights)} lights, at most {MAX_LIGHTS} per frame")
    block = np.zeros((len(_FIELDS) * MAX_LIGHTS + 1, 4), dtype=np.float32)
    position_kind, axis, intensity, shape, spot_x, spot_y, spot_z = (
        block[i * MAX_LIGHTS : (i + 1) * MAX_LIGHTS] for i in range(len(_FIELDS))
    )
    for i, light in enumerate(lights):
        position_kind[i, :3] = light.position
        position_kind[i, 3] = KIND_CODES[light.kind]
        axis[i, :3] = light.axis
        axis[i, 3] = light.soft_radius_sq
        intensity[i, :3] = light.intensity
        shape[i, :2] = (light.spot_cos_half, light.spot_smooth)
        spot_x[i, :3], spot_y[i, :3], spot_z[i, :3] = light.spot_frame
    block[-1, :3] = ambient
    block[-1, 3] = len(lights)
    return block.ravel()
