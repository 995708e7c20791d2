"""Planar projected shadows (Blinn 1988, thesis 7.2.1) onto receivers the user marks
(object.lucent.shadow_receiver): every caster is flattened onto each receiver's plane, per AA
sample, into the light's screen-space shadow mask (the masks shadow volumes use too). Only
marked receivers show these shadows, as in the thesis, where the stencil restricts them to the
plane; anti-shadows (casters behind the plane or beyond a point light) are rejected.
"""

import gpu
import numpy as np

from .shader_library import join_sources

PASS_TYPEDEF = """struct PlanarPassBlock {
  mat4 view_projection;
  vec4 plane; /* n.x + d = 0, n unit */
  vec4 light; /* (position, 1) or (-direction, 0) */
};
"""
# Window-depth tolerance between the flattened caster and the receiver it lies on: both are
# the same plane, so they differ by rounding (~1e-7); 1e-5 still rejects anything 0.1 mm off
# the plane at 10 m with a 0.1 m near clip.
PLANAR_DEPTH_EPSILON = 1.0e-5


def planar_pass_info() -> gpu.types.GPUShaderCreateInfo:
    iface = gpu.types.GPUStageInterfaceInfo("lucent_planar_iface")
    iface.smooth("FLOAT", "v_side")
    info = gpu.types.GPUShaderCreateInfo()
    info.define("LUCENT_PLANAR_DEPTH_EPSILON", repr(PLANAR_DEPTH_EPSILON))
    info.vertex_in(0, "VEC3", "position")
    info.vertex_out(iface)
    info.push_constant("MAT4", "model_matrix")
    info.typedef_source(PASS_TYPEDEF)
    info.uniform_buf(0, "PlanarPassBlock", "planar_pass")
    info.sampler(0, "DEPTH_2D", "receiver_depth")
    info.fragment_out(0, "FLOAT", "out_mask")
    info.vertex_source(join_sources(["planar_shadow_vert.glsl"]))
    info.fragment_source(join_sources(["planar_shadow_frag.glsl"]))
    return info


def receiver_plane(mesh, matrix_world) -> np.ndarray | None:
    """(n, d) of a planar receiver in world space (its first triangle's plane), or None."""
    if not len(mesh.triangles):
        return None
    m = np.asarray(matrix_world, dtype=np.float64)
    corners = mesh.positions[mesh.triangles[0]].astype(np.float64) @ m[:3, :3].T + m[:3, 3]
    normal = np.cross(corners[1] - corners[0], corners[2] - corners[0])
    length = np.linalg.norm(normal)
    if length == 0.0:
        return None
    normal /= length
    return np.append(normal, -normal @ corners[0])


def homogeneous_light(light) -> np.ndarray:
    if light.kind == "SUN":
        return np.append(-np.asarray(light.axis, dtype=np.float64), 0.0)
    return np.append(np.asarray(light.position, dtype=np.float64), 1.0)


def planar_block(view_projection, plane, light) -> np.ndarray:
    """PlanarPassBlock (std140); the plane is flipped to face the light, so P.L > 0."""
    light_h = homogeneous_light(light)
    plane = np.asarray(plane, dtype=np.float64)
    if plane @ light_h < 0.0:
        plane = -plane
    return np.concatenate(
        [
            np.asarray(view_projection, dtype=np.float32).T.ravel(),
            plane.astype(np.float32),
            light_h.astype(np.float32),
        ]
    )
