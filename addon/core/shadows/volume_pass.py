"""Shadow-volume counting on the GPU (thesis 7.2.2), without a stencil buffer, and the pass
that counts a frame's volumes per AA sample into its screen-space masks (VolumeMaskPass).

The gpu module has no stencil, so the count is the additive blend (ADDITIVE_PREMULT) of +-1
per volume face into an R32F texture, depth-tested against the scene's depth texture, with
depth writes and face culling off. A pixel is in shadow where the count is > 0 (a float
count: test `count > 0.5`).

API (call inside a GPU context, i.e. RenderEngine.render()):

    proj = volume_projection(camera.projection_matrix, camera.is_orthographic)
    view_projection = proj @ camera.view_matrix
    depth = render_scene_depth((w, h), view_projection, [(world_vertices, triangles), ...])
    count = count_shadow_volume(depth, view_projection, [volume, ...], method="AUTO")
    pixels = read_count(count)                       # (h, w) float32, rows bottom-up

Conventions the counting pass expects:
- `depth_texture` is a DEPTH_COMPONENT32F texture holding the scene's depth rendered with
  *exactly* `view_projection` (same matrix, GL depth range [0, 1], cleared to 1.0). For
  perspective cameras that matrix must have an infinite far plane (infinite_far_projection):
  volume vertices at infinity (w = 0) project to window depth 1 - eps/2 there, behind every
  surface but in front of the cleared 1.0, and nothing is lost to far clipping; Blender's
  gpu.state has no depth clamp to do this otherwise. The renderer's usual depth pass can be
  reused by drawing it with this view_projection. Orthographic cameras cannot project w = 0
  vertices: build their volumes with silhouette_volume(..., extrude_distance=d), ending inside
  the camera's far plane, and pass the orthographic projection unchanged.
- The caster's own depth must come from the same vertex positions as its volume (the same
  world vertices through the same matrix) or its caps z-fight; with DARK caps that only
  touches surfaces facing away from the light.
- method: "ZPASS" (depth LESS, front +1 / back -1) is exact while the near clip rectangle is
  outside every volume; "ZFAIL" (depth GREATER, front -1 / back +1; Carmack's reverse) is
  exact for closed volumes wherever the camera is; "AUTO" picks z-fail per volume where
  volume_geometry.camera_inside_volume (conservative) says the near plane may touch it.
- The view_projection must not mirror (det of its 3x3 > 0 for a right-handed camera): the
  front-face test relies on the volume's outward counter-clockwise winding.
"""

import gpu
import numpy as np

from ..blocks import gl_matrix
from ..graph.gpu_passes import GpuPass
from ..shader_sources import join_sources
from ..surface.draws import draw_surfaces
from ..surface.sample_camera import sample_frame
from ..variant import DEPTH_ONLY
from .screen_masks import MASK_DEPTH, shadow_mask
from .volume_geometry import ShadowVolume, camera_inside_volume

METHODS = ("ZPASS", "ZFAIL", "AUTO")
INFINITE_FAR_EPSILON = 1.0e-6  # Everitt & Kilgard's epsilon; w = 0 lands at depth 1 - eps/2


def infinite_far_projection(projection, epsilon: float = INFINITE_FAR_EPSILON) -> np.ndarray:
    """The OpenGL perspective `projection` with its far plane moved to infinity.

    Keeps the near plane (and any lens shift); z_clip = -(1 - eps) z_eye - (2 - eps) near.
    """
    p = np.array(projection, dtype=np.float64)
    if p[3, 3] != 0.0:
        raise ValueError("infinite_far_projection needs a perspective projection")
    near = p[2, 3] / (p[2, 2] - 1.0)
    p[2, 2] = -(1.0 - epsilon)
    p[2, 3] = -(2.0 - epsilon) * near
    return p


def volume_projection(projection, is_orthographic: bool) -> np.ndarray:
    """The projection for the counting pass and its scene depth: infinite-far for a
    perspective camera, the orthographic one unchanged (use finite extrusion there)."""
    if is_orthographic:
        return np.array(projection, dtype=np.float64)
    return infinite_far_projection(projection)


def choose_method(view_projection, volume: ShadowVolume, method: str = "AUTO") -> str:
    """'ZPASS' or 'ZFAIL' for this volume ('AUTO': z-fail when the camera may be inside)."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if method != "AUTO":
        return method
    return "ZFAIL" if camera_inside_volume(view_projection, volume) else "ZPASS"


def shader_info():
    """GPUShaderCreateInfo of the counting shader (also draws the scene depth)."""
    info = gpu.types.GPUShaderCreateInfo()
    info.vertex_in(0, "VEC4", "position")
    info.push_constant("MAT4", "view_projection")
    info.push_constant("FLOAT", "count_sign")
    info.fragment_out(0, "FLOAT", "out_count")
    info.vertex_source(join_sources(["shadows/shadow_volume_vert.glsl"]))
    info.fragment_source(join_sources(["shadows/shadow_volume_frag.glsl"]))
    return info


def get_shader(shaders=None):
    """The counting shader, from a ShaderCache when given (else compiled now)."""
    if shaders is not None:
        return shaders.get(("shadow_volume",), shader_info)
    return gpu.shader.create_from_info(shader_info())


_FORMAT = None


def _vertex_format():
    global _FORMAT
    if _FORMAT is None:
        _FORMAT = gpu.types.GPUVertFormat()
        _FORMAT.attr_add(id="position", comp_type="F32", len=4, fetch_mode="FLOAT")
    return _FORMAT


def make_batch(vertices, indices):
    """A TRIS GPUBatch of (M, 3 or 4) positions (w = 1 added to 3-vectors) and (K, 3) indices."""
    v = np.asarray(vertices, dtype=np.float32)
    if v.shape[1] == 3:
        v = np.concatenate([v, np.ones((len(v), 1), np.float32)], axis=1)
    v = np.ascontiguousarray(v)
    vbo = gpu.types.GPUVertBuf(_vertex_format(), len(v))
    vbo.attr_fill("position", v)
    ibo = gpu.types.GPUIndexBuf(
        type="TRIS", seq=np.ascontiguousarray(np.asarray(indices, dtype=np.uint32).reshape(-1, 3))
    )
    return gpu.types.GPUBatch(type="TRIS", buf=vbo, elem=ibo)


def render_scene_depth(size, view_projection, meshes, *, shaders=None, depth_texture=None):
    """Depth only, for the counting pass: DEPTH_COMPONENT32F texture of `size` (w, h).

    meshes: [(world vertices (N, 3|4), triangles (T, 3)) or a GPUBatch with a 'position'
    VEC4 attribute]. Depth test LESS_EQUAL, cleared to 1.0, no culling.
    """
    width, height = int(size[0]), int(size[1])
    if depth_texture is None:
        depth_texture = gpu.types.GPUTexture((width, height), format="DEPTH_COMPONENT32F")
    framebuffer = gpu.types.GPUFrameBuffer(depth_slot=depth_texture)
    shader = get_shader(shaders)
    with framebuffer.bind():
        framebuffer.clear(depth=1.0)
        gpu.state.viewport_set(0, 0, width, height)
        gpu.state.depth_test_set("LESS_EQUAL")
        gpu.state.depth_mask_set(True)
        gpu.state.face_culling_set("NONE")
        gpu.state.blend_set("NONE")
        try:
            shader.bind()
            shader.uniform_float("view_projection", gl_matrix(view_projection).tolist())
            shader.uniform_float("count_sign", 0.0)
            for mesh in meshes:
                batch = mesh if isinstance(mesh, gpu.types.GPUBatch) else make_batch(*mesh)
                batch.draw(shader)
        finally:
            gpu.state.depth_test_set("NONE")
            gpu.state.depth_mask_set(False)
    return depth_texture


def count_shadow_volume(
    depth_texture,
    view_projection,
    volumes,
    method: str = "AUTO",
    *,
    target=None,
    shaders=None,
    clear: bool = True,
):
    """Count the shadow volumes over the scene depth; returns the R32F count texture.

    depth_texture: DEPTH_COMPONENT32F scene depth drawn with `view_projection` (module
    docstring); it is only read (depth mask off). volumes: a ShadowVolume or a list of them
    (e.g. every caster of one light), or (vertices (M, 4), indices (K, 3)) pairs - pairs have
    no caster data, so 'AUTO' counts them with z-fail. method: 'ZPASS' | 'ZFAIL' | 'AUTO'
    (per volume). target: an R32F texture of the depth's size to reuse; clear=False adds to
    its contents. shaders: a ShaderCache to keep the compiled shader in.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if isinstance(volumes, ShadowVolume) or (
        isinstance(volumes, tuple) and len(volumes) == 2 and hasattr(volumes[0], "shape")
    ):
        volumes = [volumes]
    width, height = depth_texture.width, depth_texture.height
    if target is None:
        target = gpu.types.GPUTexture((width, height), format="R32F")
    framebuffer = gpu.types.GPUFrameBuffer(depth_slot=depth_texture, color_slots=(target,))
    shader = get_shader(shaders)
    groups = {"ZPASS": [], "ZFAIL": []}
    for volume in volumes:
        if isinstance(volume, ShadowVolume):
            if len(volume.indices) == 0:
                continue
            groups[choose_method(view_projection, volume, method)].append(
                make_batch(volume.vertices, volume.indices)
            )
        else:
            vertices, indices = volume
            if len(indices) == 0:
                continue
            groups["ZPASS" if method == "ZPASS" else "ZFAIL"].append(make_batch(vertices, indices))
    with framebuffer.bind():
        if clear:
            framebuffer.clear(color=(0.0, 0.0, 0.0, 0.0))
        gpu.state.viewport_set(0, 0, width, height)
        gpu.state.depth_mask_set(False)
        gpu.state.face_culling_set("NONE")
        gpu.state.blend_set("ADDITIVE_PREMULT")
        try:
            shader.bind()
            shader.uniform_float("view_projection", gl_matrix(view_projection).tolist())
            for name, test, sign in (("ZPASS", "LESS", 1.0), ("ZFAIL", "GREATER", -1.0)):
                if not groups[name]:
                    continue
                gpu.state.depth_test_set(test)
                shader.uniform_float("count_sign", sign)
                for batch in groups[name]:
                    batch.draw(shader)
        finally:
            gpu.state.blend_set("NONE")
            gpu.state.depth_test_set("NONE")
    return target


def read_count(texture) -> np.ndarray:
    """(height, width) float32 of an R32F texture, rows bottom-up."""
    buffer = texture.read()
    buffer.dimensions = texture.width * texture.height  # flat: the n-d strides are wrong
    return np.asarray(buffer, dtype=np.float32).reshape(texture.height, texture.width).copy()


class VolumeMaskPass(GpuPass):
    """This sample's shadow-volume count per light (Heidmann 1991, z-fail where the camera
    may be inside): the scene's depth through the jittered, infinite-far projection, then
    +-1 per volume face into an R32F mask; a pixel is shadowed where the count is > 0."""

    kind = "shadow_volume_mask"

    def execute(self, node, ctx):
        volumes = ctx.frame.volumes.volumes
        orthographic = ctx.camera.is_orthographic
        view_projection, frame_ubo = sample_frame(
            ctx, node, lambda projection: volume_projection(projection, orthographic)
        )
        depth = ctx.texture(MASK_DEPTH)
        fb = ctx.framebuffer(depth=MASK_DEPTH)
        with fb.bind():
            fb.clear(depth=1.0)
            draw_surfaces(ctx, ctx.depth_draws(DEPTH_ONLY), frame_ubo)
            for slot, light in enumerate(sorted(volumes)):
                count_shadow_volume(
                    depth,
                    view_projection,
                    volumes[light],
                    "AUTO",
                    target=ctx.texture(shadow_mask(slot)),
                    shaders=self.renderer.shaders,
                )
                ctx.draw_calls += sum(len(v.indices) > 0 for v in volumes[light])
        return fb
