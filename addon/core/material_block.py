"""A material's parameters packed into one std140 uniform block (see shaders/shading.glsl)."""

import numpy as np

from ..reference.diffuse import oren_nayar_ab

TYPEDEF = """struct MaterialBlock {
  vec4 base_color;             /* rgb: diffuse colour where no texture is linked */
  vec4 specular_color;         /* rgb */
  vec4 weights;                /* x kd, y ks, z exponent n, w Minnaert m */
  vec4 roughness;              /* x Oren-Nayar A, y Oren-Nayar B, z Ward sigma */
  vec4 anisotropy;             /* x Ward sigma_x, y Ward sigma_y */
  vec4 anisotropy_direction;   /* xyz object space: T = N x direction */
};
"""


def pack_material(material) -> np.ndarray:
    block = np.zeros((6, 4), dtype=np.float32)
    block[0, :3] = material.base_color[:3]
    block[1, :3] = material.specular_color[:3]
    block[2] = (
        material.diffuse_weight,
        material.specular_weight,
        material.exponent,
        material.minnaert_m,
    )
    a, b = oren_nayar_ab(material.roughness)
    block[3, :3] = (a, b, material.ward_sigma)
    block[4, :2] = (material.ward_sigma_x, material.ward_sigma_y)
    block[5, :3] = material.anisotropy_direction
    return block.ravel()
