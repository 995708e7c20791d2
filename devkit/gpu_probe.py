"""Run GLSL library functions on the GPU, one point per pixel, and read the results back.

Blender creates its headless GPU (EGL) context only inside RenderEngine.render() of an engine
with bl_use_gpu_context, and the gpu module raises SystemError outside it. So:

- `run_on_gpu(fn)` renders a 4x4 frame with a test-only engine whose render() calls fn();
  fn's result is returned and its exception re-raised here. Calls nest: inside fn, another
  run_on_gpu (or probe) just runs in the context already current.
- `probe(library_files, body, inputs)` compiles the same shaders/ files the renderer uses
  (lucent.core.shader_sources.join_sources) plus a fragment main that texelFetches each named
  input (one RGBA32F texture per input, one point per texel), runs `body` (GLSL that assigns
  `vec4 result`), and returns the (points, 4) float32 results. Several probes in one render:
  `run_on_gpu(lambda: (probe(...), probe(...)))`.

Example::

    out = probe(("guards.glsl",), "result = vec4(safe_normalize(v.xyz), 0.0);", {"v": vs})
"""

import atexit
import math
import re

import bpy
import numpy as np

ENGINE_ID = "LUCENT_TEST_GPU_PROBE"
_ROW = 128  # points per texture row
_MAX_SAMPLERS = 16  # the GL minimum of fragment texture units
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class _Job:
    def __init__(self, fn):
        self.fn = fn
        self.ran = False
        self.result = None
        self.error = None


_job = None  # the job of the render in progress
_inside = False  # True while fn runs in the render's GPU context


class _ProbeEngine(bpy.types.RenderEngine):
    bl_idname = ENGINE_ID
    bl_label = "Lucent GPU probe (tests only)"
    bl_use_gpu_context = True

    def render(self, depsgraph):
        global _inside
        job = _job
        if job is None or job.ran:  # one call per render, whatever the view layers
            return
        job.ran = True
        _inside = True
        try:
            job.result = job.fn()
        except BaseException as exc:  # Blender would only print it: hand it to the test
            job.error = exc
        finally:
            _inside = False


def _ensure_registered():
    if not _ProbeEngine.is_registered:
        bpy.utils.register_class(_ProbeEngine)
        # Unregistered at exit as an add-on is: a Python class still registered when the
        # interpreter shuts down crashes bpy 4.2 at exit (status 139).
        atexit.register(_unregister)


def _unregister():
    if _ProbeEngine.is_registered:
        bpy.utils.unregister_class(_ProbeEngine)


def run_on_gpu(fn):
    """fn() inside Blender's render GPU context; returns its result, re-raises its errors.

    Renders the current scene with the probe engine at 4x4 px and restores the scene's engine,
    resolution, border, compositing and camera afterwards (a temporary camera is made when the
    scene has none, since Blender refuses to render without one).
    """
    global _job
    if _inside:
        return fn()
    _ensure_registered()
    scene = bpy.context.scene
    r = scene.render
    saved = {
        name: getattr(r, name)
        for name in (
            "engine",
            "resolution_x",
            "resolution_y",
            "resolution_percentage",
            "use_border",
            "use_compositing",
            "use_sequencer",
        )
    }
    saved_camera = scene.camera
    temp_camera = None
    job = _Job(fn)
    try:
        if scene.camera is None:
            temp_camera = bpy.data.objects.new(
                "lucent_probe_camera", bpy.data.cameras.new("lucent_probe_camera")
            )
            scene.collection.objects.link(temp_camera)
            scene.camera = temp_camera
        r.engine = ENGINE_ID
        r.resolution_x = r.resolution_y = 4
        r.resolution_percentage = 100
        r.use_border = False
        r.use_compositing = False
        r.use_sequencer = False
        _job = job
        bpy.ops.render.render(write_still=False)
    finally:
        _job = None
        for name, value in saved.items():
            setattr(r, name, value)
        scene.camera = saved_camera
        if temp_camera is not None:
            camera_data = temp_camera.data
            bpy.data.objects.remove(temp_camera)
            bpy.data.cameras.remove(camera_data)
    if job.error is not None:
        raise job.error
    if not job.ran:
        raise RuntimeError("Blender did not call the GPU probe engine's render()")
    return job.result


def _as_points(name, values) -> np.ndarray:
    a = np.asarray(values, dtype=np.float32)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2 or not 1 <= a.shape[1] <= 4:
        raise ValueError(f"input {name!r}: expected (points,) or (points, 1..4), got {a.shape}")
    return a


def _upload(gpu, pixels):
    """(height, width, 4) float32 -> RGBA32F texture, pixels[y, x] = texel (x, y)."""
    pixels = np.ascontiguousarray(pixels, dtype=np.float32)
    height, width = pixels.shape[:2]
    buffer = gpu.types.Buffer("FLOAT", pixels.size, pixels.ravel())
    return gpu.types.GPUTexture((width, height), format="RGBA32F", data=buffer)


def _fragment_source(library_files, body, inputs, sampler_names) -> str:
    from lucent.core.shader_sources import join_sources

    fetches = "".join(
        f"  vec4 {name} = texelFetch({sampler_names[name]}, lucent_probe_px, 0);\n"
        for name in inputs
    )
    main = (
        "/* ---- gpu_probe main ---- */\n"
        "void main()\n{\n"
        "  ivec2 lucent_probe_px = ivec2(gl_FragCoord.xy);\n"
        f"{fetches}"
        "  vec4 result = vec4(0.0);\n"
        f"{body}\n"
        "  lucent_probe_out = result;\n"
        "}\n"
    )
    return join_sources(library_files) + "\n" + main


def probe(library_files, body, inputs, *, textures=None, defines=None) -> np.ndarray:
    """Evaluate `body` once per point on the GPU; returns (points, 4) float32.

    library_files: shaders/ file names, in dependency order (e.g. SURFACE_FRAGMENT_LIBRARY).
    body: GLSL statements assigning `vec4 result`; each input is a `vec4` of its name
        (components past the given ones are 0).
    inputs: {name: (points,) or (points, 1..4) array}, all with the same number of points;
        float32 on the GPU, so pass float32-representable values for exact comparisons.
    textures: {name: (height, width, 4) array}, bound as `sampler2D name` (RGBA32F, rows
        bottom-up, pixels[y, x] = texel (x, y)).
    defines: {name: value} added before the library.

    Inputs the body does not mention are neither declared nor bound; one the compiler still
    optimises out is left unbound (the gpu module raises ValueError for missing uniforms).
    """
    textures = dict(textures or {})
    arrays = {name: _as_points(name, values) for name, values in inputs.items()}
    for name in [*arrays, *textures]:
        if not _IDENT.match(name) or name.startswith(("gl_", "lucent_probe_")):
            raise ValueError(f"{name!r} is not usable as a GLSL name here")
    counts = {len(a) for a in arrays.values()}
    if len(counts) != 1:
        raise ValueError(f"inputs must have the same number of points, got {sorted(counts)}")
    n = counts.pop()
    if n == 0:
        return np.zeros((0, 4), dtype=np.float32)
    used = {k: a for k, a in arrays.items() if re.search(rf"\b{k}\b", body)}
    used_textures = {k: t for k, t in textures.items() if re.search(rf"\b{k}\b", body)}
    if len(used) + len(used_textures) > _MAX_SAMPLERS:
        raise ValueError(f"at most {_MAX_SAMPLERS} inputs and textures per probe")
    return run_on_gpu(
        lambda: _probe_in_context(library_files, body, used, used_textures, dict(defines or {}), n)
    )


def _probe_in_context(library_files, body, inputs, textures, defines, n):
    import gpu
    from gpu_extras.batch import batch_for_shader

    from lucent.core.shader_sources import join_sources

    width = min(n, _ROW)
    height = math.ceil(n / width)
    if height > gpu.capabilities.max_texture_size_get():
        raise ValueError(f"{n} points do not fit one texture of {width} px rows")
    sampler_names = {name: f"lucent_probe_in_{name}" for name in inputs}

    info = gpu.types.GPUShaderCreateInfo()
    for name, value in defines.items():
        info.define(name, str(value))
    info.vertex_in(0, "VEC2", "corner")
    slot = 0
    for name in inputs:
        info.sampler(slot, "FLOAT_2D", sampler_names[name])
        slot += 1
    for name in textures:
        info.sampler(slot, "FLOAT_2D", name)
        slot += 1
    info.fragment_out(0, "VEC4", "lucent_probe_out")
    info.vertex_source(join_sources(["fullscreen_vert.glsl"]))
    info.fragment_source(_fragment_source(library_files, body, inputs, sampler_names))
    shader = gpu.shader.create_from_info(info)

    bound = {}
    for name, values in inputs.items():
        pixels = np.zeros((width * height, 4), dtype=np.float32)
        pixels[:n, : values.shape[1]] = values
        bound[sampler_names[name]] = _upload(gpu, pixels.reshape(height, width, 4))
    for name, pixels in textures.items():
        pixels = np.asarray(pixels, dtype=np.float32)
        if pixels.ndim != 3 or pixels.shape[2] != 4:
            raise ValueError(f"texture {name!r}: expected (height, width, 4), got {pixels.shape}")
        bound[name] = _upload(gpu, pixels)

    target = gpu.types.GPUTexture((width, height), format="RGBA32F")
    framebuffer = gpu.types.GPUFrameBuffer(color_slots=(target,))
    batch = batch_for_shader(shader, "TRIS", {"corner": [(-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0)]})
    gpu.state.blend_set("NONE")
    gpu.state.depth_test_set("NONE")
    with framebuffer.bind():
        framebuffer.clear(color=(0.0, 0.0, 0.0, 0.0))
        gpu.state.viewport_set(0, 0, width, height)
        shader.bind()
        for sampler, texture in bound.items():
            try:
                shader.uniform_sampler(sampler, texture)
            except ValueError:
                pass  # optimised out: the body does not depend on it
        batch.draw(shader)
    # Flatten before NumPy: the multi-dimensional Buffer has wrong strides (see read_texture).
    buffer = target.read()
    buffer.dimensions = width * height * 4
    out = np.asarray(buffer, dtype=np.float32).reshape(width * height, 4)
    return out[:n].copy()
