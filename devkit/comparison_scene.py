"""The Cycles-agreement scene: a Lambert ground plane, a smooth sphere and a flat cube under
one light of each type, rendered by any engine (tests, scripts/accuracy_report.py and
scripts/picture_check.py use it)."""

import math

import numpy as np

from .builders import (
    add_camera,
    add_cube,
    add_light,
    add_plane,
    add_sphere,
    degrees,
    diffuse_material,
    empty_scene,
    look_at_rotation,
    set_world_color,
)
from .image_masks import dilate, shift
from .render_io import render_passes

SIZE = (96, 64)
CAMERA = {"location": (0.6, -5.0, 3.4), "target": (0.0, 0.2, 0.35)}
WORLD = ((0.3, 0.5, 0.8), 1.5)
OBJECT_INDEX = {"cube": 1, "sphere": 2}  # Cycles' IndexOB pass, to check the mask covers them

# name: (light settings for scene_utils.add_light, Cycles samples at pixel-centre filtering)
LIGHT_CASES = {
    # A coloured point light of zero radius: Cycles' estimate is exact at 1 spp.
    "point": (
        {"kind": "POINT", "energy": 150.0, "location": (1.5, -1.5, 2.5), "color": (1.0, 0.7, 0.4)},
        1,
    ),
    # Radius 0.25 with soft falloff: Cycles samples the disc, so it needs samples to converge.
    "point_soft": (
        {
            "kind": "POINT",
            "energy": 150.0,
            "location": (1.5, -1.5, 2.5),
            "shadow_soft_size": 0.25,
            "use_soft_falloff": True,
        },
        64,
    ),
    # A sharp sun (angle 0) with a light exposure of 0.7 stops.
    "sun": (
        {
            "kind": "SUN",
            "energy": 2.5,
            "rotation": degrees(35, 15, 0),
            "angle": 0.0,
            "exposure": 0.7,
        },
        1,
    ),
    # A blended spot aimed past the objects, its cone squashed by a non-uniform object scale.
    "spot": (
        {
            "kind": "SPOT",
            "energy": 400.0,
            "location": (-0.5, -1.0, 3.5),
            "target": (0.0, 0.3, 0.0),
            "scale": (1.0, 0.8, 1.0),
            "spot_size": math.radians(60.0),
            "spot_blend": 0.4,
            "color": (0.6, 0.8, 1.0),
        },
        1,
    ),
}


# Area lights of each shape (Cycles integrates them exactly; so does Lucent, see
# shaders/lighting/area_lights.glsl): near and large (the receivers within a size of them),
# tilted so the horizon of part of the scene cuts them, and non-uniform.
AREA_CASES = {
    "square_near": (
        {"kind": "AREA", "energy": 200.0, "location": (0.3, -0.2, 1.8), "size": 2.0},
        256,
    ),
    "rectangle_tilted": (
        {
            "kind": "AREA",
            "energy": 300.0,
            "location": (1.8, -1.2, 1.2),
            "rotation": degrees(40, 35, 0),
            "shape": "RECTANGLE",
            "size": 2.5,
            "size_y": 0.8,
        },
        256,
    ),
    "disk": (
        {
            "kind": "AREA",
            "energy": 200.0,
            "location": (0.3, -0.2, 1.8),
            "shape": "DISK",
            "size": 1.8,
        },
        256,
    ),
    "ellipse_scaled": (
        {
            "kind": "AREA",
            "energy": 200.0,
            "location": (-0.5, 0.5, 2.0),
            "rotation": degrees(20, 0, 30),
            "scale": (1.0, 1.6, 1.0),
            "shape": "ELLIPSE",
            "size": 2.2,
            "size_y": 0.6,
        },
        256,
    ),
}


# -- scenes ----------------------------------------------------------------------------------


def build_scene(engine, light=None, world=None, size=SIZE, objects="all", shadows=False):
    """The comparison scene for `engine`; `light` is a LIGHT_CASES settings dict.

    objects="all": ground plane, smooth sphere and a flat cube with a Principled material
    (Specular IOR Level 0, roughness 1, which Cycles shades as Lambert). objects="sphere": the
    sphere alone, for the world test (a convex object sees the whole world unoccluded).
    """
    scene = empty_scene(*size, engine=engine)
    if objects == "all":
        add_plane(size=12.0, material=diffuse_material("Ground", (0.8, 0.8, 0.8)))
        cube = add_cube(
            size=0.9,
            location=(-1.0, 0.3, 0.45),
            rotation=degrees(0, 0, 30),
            material=diffuse_material("Cube", (0.7, 0.5, 0.3), principled=True),
        )
        cube.pass_index = OBJECT_INDEX["cube"]
    sphere = add_sphere(
        radius=0.65,
        segments=48,
        rings=24,
        location=(0.75, 0.3, 0.65),
        smooth=True,
        material=diffuse_material("Sphere", (0.5, 0.6, 0.7)),
    )
    sphere.pass_index = OBJECT_INDEX["sphere"]
    location = CAMERA["location"]
    add_camera(location=location, rotation=look_at_rotation(location, CAMERA["target"]))
    if light is not None:
        settings = dict(light)
        kind = settings.pop("kind")
        target = settings.pop("target", None)
        scale = settings.pop("scale", None)
        obj = add_light(kind, **settings)
        if target is not None:
            obj.rotation_euler = look_at_rotation(obj.location, target)
        if scale is not None:
            obj.scale = scale
        # Shading alone unless `shadows`: then visibility is compared too.
        obj.data.use_shadow = shadows
        if kind == "AREA" and not shadows and engine == "CYCLES":
            # Cycles' BSDF-sampled rays that reach an area light are occluded by geometry
            # whatever use_shadow says (measured: a sphere darkened an unshadowed floor by
            # 0.5 %, 5 % in the comparison scene); light sampling alone honours it.
            obj.data.cycles.use_multiple_importance_sampling = False
    if world is not None:
        set_world_color(scene, *world)
    scene.view_layers[0].use_pass_z = True
    return scene


def setup_cycles(scene, samples, pixel_filter="POINT"):
    """Cycles on the CPU with direct light only. pixel_filter "POINT" samples pixel centres
    (a 0.01 px Gaussian); "BLACKMAN_HARRIS" uses the filter of scene.render.filter_size."""
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = samples
    cycles.use_adaptive_sampling = False
    cycles.use_denoising = False
    cycles.max_bounces = 0
    cycles.seed = 0
    cycles.light_sampling_threshold = 0.0  # no probabilistic termination of light samples
    if pixel_filter == "POINT":
        cycles.pixel_filter_type = "GAUSSIAN"
        cycles.filter_width = 0.01
    else:
        cycles.pixel_filter_type = "BLACKMAN_HARRIS"
        cycles.filter_width = scene.render.filter_size
    scene.view_layers[0].use_pass_normal = True  # for comparison_mask
    scene.view_layers[0].use_pass_object_index = True
    return scene


def render_cycles(folder, samples, pixel_filter="POINT", **scene_kw):
    scene = setup_cycles(build_scene("CYCLES", **scene_kw), samples, pixel_filter)
    return render_passes(scene, folder, "cycles")


def render_lucent(folder, aa_samples=1, filter_size=None, lucent=None, **scene_kw):
    """Lucent's render of build_scene(**scene_kw); `filter_size`: the pixel filter's (None:
    Blender's default), `lucent`: other scene.lucent settings by name."""
    scene = build_scene("LUCENT", **scene_kw)
    scene.lucent.aa_samples = aa_samples
    if filter_size is not None:
        scene.render.filter_size = filter_size
    for name, value in (lucent or {}).items():
        setattr(scene.lucent, name, value)
    return render_passes(scene, folder, "lucent")


# -- masks and statistics --------------------------------------------------------------------


def normal_pass(passes):
    normal = passes["Normal"]
    if isinstance(normal, dict):  # read_multilayer_exr keeps X/Y/Z passes as components
        normal = np.stack([normal[c] for c in "XYZ"], axis=-1)
    return normal[..., :3]


def comparison_mask(
    reference,
    depth,
    normal,
    *,
    lit_fraction=0.05,
    erode=2,
    depth_tolerance=0.01,
    crease_degrees=20.0,
):
    """Lit pixels away from edges, from a reference render's Combined, Depth and Normal.

    Edges: no surface hit (Depth >= 1e9); a silhouette or self-occlusion, where the depth's
    second difference across the pixel exceeds `depth_tolerance` of the depth (a smooth
    surface changes its slope slowly, an occlusion boundary jumps); a crease, where the
    normal turns by more than `crease_degrees` to a 4-neighbour; unlit, where the reference is
    below `lit_fraction` of its 99th percentile (terminators, the spot's cone edge). The mask
    is what remains after growing all of these by `erode` px.
    """
    hit = depth < 1.0e9
    edges = ~hit
    for dy, dx in ((0, 1), (1, 0)):
        second = shift(depth, dy, dx, np.inf) + shift(depth, -dy, -dx, np.inf) - 2.0 * depth
        edges |= ~(np.abs(second) <= depth_tolerance * depth)
    cos_crease = math.cos(math.radians(crease_degrees))
    for dy, dx in ((0, 1), (1, 0), (0, -1), (-1, 0)):
        edges |= np.sum(normal * shift(normal, dy, dx, 0.0), axis=-1) < cos_crease
    brightness = reference[..., :3].sum(axis=-1)
    bright = np.percentile(brightness[hit], 99.0) if hit.any() else 0.0
    lit = hit & (brightness > lit_fraction * bright)
    return lit & ~dilate(edges | ~lit, erode)


def compared_per_object(passes, mask) -> dict:
    index = passes["Object Index"]
    if isinstance(index, dict):
        index = next(iter(index.values()))
    return {name: int((mask & (np.rint(index) == i)).sum()) for name, i in OBJECT_INDEX.items()}


def relative_error_stats(test, reference, mask) -> dict:
    """Per-pixel, per-channel |test / reference - 1| over `mask`: mean, p95, max, count."""
    ref = reference[..., :3][mask].astype(np.float64)
    err = np.abs(test[..., :3][mask].astype(np.float64) / ref - 1.0).ravel()
    return {
        "mean": float(err.mean()),
        "p95": float(np.percentile(err, 95.0)),
        "max": float(err.max()),
        "pixels": int(mask.sum()),
    }


def render_against_cycles(build_scene, folder, cycles_samples=4):
    """(Cycles Combined, Lucent Combined, interior mask) of `build_scene(engine)`: Cycles with
    direct light only at pixel centres, Lucent with 1 AA sample (the same points); the mask is
    the covered pixels less a 1 px border (silhouettes are the framing tests' concern)."""
    cycles = render_passes(setup_cycles(build_scene("CYCLES"), cycles_samples), folder, "cycles")
    scene = build_scene("LUCENT")
    scene.lucent.aa_samples = 1
    lucent = render_passes(scene, folder, "lucent")
    inside = cycles["Combined"][..., 3] > 0.999
    return cycles["Combined"], lucent["Combined"], inside & ~dilate(~inside, 1)


def normal_pass_against_cycles(build, folder):
    """Lucent's and Cycles' Normal passes of `build(engine)` (1 sample at pixel centres):
    (angle between them in degrees, Cycles' tilt from +z in degrees, where Cycles hit),
    each (h, w)."""

    def scene(engine):
        built = build(engine)
        built.view_layers[0].use_pass_normal = True
        built.lucent.aa_samples = 1
        return built

    lucent = render_passes(scene("LUCENT"), folder, "lucent")["Normal"]
    cycles = render_passes(setup_cycles(scene("CYCLES"), samples=1), folder, "cycles")["Normal"]
    hit = np.linalg.norm(cycles, axis=-1) > 0.5
    angle = np.degrees(np.arccos(np.clip(np.sum(lucent * cycles, axis=-1), -1.0, 1.0)))
    tilt = np.degrees(np.arccos(np.clip(cycles[..., 2], -1.0, 1.0)))
    return angle, tilt, hit
