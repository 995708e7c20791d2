"""shaders/surface/parallax.glsl on the GPU against its float64 twin
(lucent.reference.parallax.pom_hit): a plane whose Emission Color is its UV, its relief a
height image through a Displacement node (Displacement Only), rendered with no light, so each
pixel's colour is the uv where the shader's search met the relief; the twin searches the same
bilinear image from the same base point and view. With a zero Scale the pixels are their base
uv (the camera's rays checked first)."""

import math

import bpy
import numpy as np

from devkit.builders import add_camera, add_light, add_plane, empty_scene, node_material
from devkit.render_io import render_passes
from lucent.reference.parallax import bilinear, pom_hit, relief_shadow

SIZE = (96, 96)
TEXELS = 48
MIDLEVEL, SCALE = 0.5, 0.3
CHECKER = 32
SUN_ROTATION = (math.radians(76.0), 0.0, math.radians(35.0))


def _height_image():
    y, x = (np.mgrid[0:TEXELS, 0:TEXELS] + 0.5) / TEXELS
    f = np.sin(2 * np.pi * (2 * x + y)) + 0.5 * np.sin(2 * np.pi * (3 * y - x) + 1.0)
    return (f - f.min()) / (f.max() - f.min())


def _float_image(name, values):
    image = bpy.data.images.new(name, values.shape[1], values.shape[0], float_buffer=True)
    image.colorspace_settings.name = "Non-Color"
    pixels = np.ones((*values.shape, 4), np.float32)
    pixels[..., :3] = values[..., None]
    image.pixels.foreach_set(pixels.ravel())
    return image


def _scene(scale, shadows=None, sun_angle=0.0, emission=None, steps=None):
    """`shadows`: lit by a sun with Self-Shadows `shadows` (a white diffuse plane), else
    unlit, its Emission Color its UV, or the image of `emission` (rows bottom-up) there;
    `steps`: the search's (Min Steps, Max Steps, Refinement)."""
    scene = empty_scene(*SIZE)
    scene.lucent.aa_samples = 1
    mat = node_material(f"UV relief {scale}")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    bsdf.inputs["Specular IOR Level"].default_value = 0.0
    bsdf.inputs["Emission Strength"].default_value = 1.0
    if emission is not None:
        colour = nodes.new("ShaderNodeTexImage")
        colour.image = _float_image(f"emission {scale}", emission)
        links.new(colour.outputs["Color"], bsdf.inputs["Emission Color"])
    elif shadows is None:
        links.new(nodes.new("ShaderNodeTexCoord").outputs["UV"], bsdf.inputs["Emission Color"])
    else:
        bsdf.inputs["Base Color"].default_value = (0.8, 0.8, 0.8, 1.0)
        bsdf.inputs["Emission Strength"].default_value = 0.0
        mat.lucent.parallax_self_shadows = shadows
        add_light("SUN", energy=2.0, rotation=SUN_ROTATION, angle=math.radians(sun_angle))
    texture = nodes.new("ShaderNodeTexImage")
    texture.image = _float_image(f"height {scale}", _height_image())
    displacement = nodes.new("ShaderNodeDisplacement")
    displacement.inputs["Midlevel"].default_value = MIDLEVEL
    displacement.inputs["Scale"].default_value = scale
    links.new(texture.outputs["Color"], displacement.inputs["Height"])
    links.new(displacement.outputs[0], nodes["Material Output"].inputs["Displacement"])
    mat.displacement_method = "DISPLACEMENT"
    if steps is not None:
        settings = mat.lucent
        settings.parallax_min_steps, settings.parallax_max_steps, settings.parallax_refinement = (
            steps
        )
    add_plane(size=2.0, material=mat)
    add_camera(location=(0.0, -1.6, 1.6), rotation=(math.radians(45), 0.0, 0.0), lens=35)
    return scene


def _base_points(scene):
    """Each pixel centre's ray: (uv where it meets the plane z = 0, V towards the eye, hit)."""
    bpy.context.view_layer.update()  # the camera's matrix_world
    camera = scene.camera
    matrix = np.array(camera.matrix_world)
    frame = np.array([tuple(v) for v in camera.data.view_frame(scene=scene)])  # TR BR BL TL
    right, bottom_left, top_left = frame[0], frame[2], frame[3]
    w, h = SIZE
    i, j = np.meshgrid((np.arange(w) + 0.5) / w, (np.arange(h) + 0.5) / h)
    local = (
        bottom_left[None, None]
        + i[..., None] * (right - top_left)[None, None]
        + j[..., None] * (top_left - bottom_left)[None, None]
    )
    origin = matrix[:3, 3]
    d = local.reshape(-1, 3) @ matrix[:3, :3].T
    s = -origin[2] / d[:, 2]
    P = origin + s[:, None] * d
    V = origin - P
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    uv = (P[:, :2] + 1.0) / 2.0
    on_plane = np.all((uv > 0.02) & (uv < 0.98), axis=1)
    return uv, V, on_plane


def _rendered_uv(scene, folder, name):
    """(pixels, 2) the render's red and green, rows bottom-up as _base_points's."""
    return render_passes(scene, folder, name)["Combined"][::-1, :, :2].reshape(-1, 2)


def test_the_search_settings_reach_the_shader(tmp_path):
    """Material > Settings: 2 to 3 steps and no refinement, on the GPU and in the twin alike
    (a coarse search lands on other layers than the default one's)."""
    uv0, V, on_plane = _base_points(_scene(0.0))
    steps = (2, 3, 0)
    coarse = _rendered_uv(_scene(SCALE, steps=steps), tmp_path, "coarse")
    low_high = ((0.0 - MIDLEVEL) * SCALE, (1.0 - MIDLEVEL) * SCALE)
    twin = pom_hit(_height_image(), uv0, V, MIDLEVEL, SCALE, 2.0, *steps, low_high=low_high)
    default = pom_hit(_height_image(), uv0, V, MIDLEVEL, SCALE, 2.0, low_high=low_high)
    inside = on_plane & np.all((twin > 0.01) & (twin < 0.99), axis=1)
    err = np.linalg.norm(coarse[inside] - twin[inside], axis=1) * TEXELS
    apart = np.linalg.norm(default[inside] - twin[inside], axis=1) * TEXELS
    print(f"coarse GPU vs twin: median {np.median(err):.4f}; coarse vs default {apart.mean():.3f}")
    # Measured: median 0 texel from the twin; 0.124 texel on average from the default search.
    assert apart.mean() > 0.05  # the settings matter
    assert np.median(err) < 0.01 and np.mean(err > 0.5) < 0.03


def test_parallax_gpu_matches_twin(tmp_path):
    flat_scene = _scene(0.0)
    uv0, V, on_plane = _base_points(flat_scene)
    flat = _rendered_uv(flat_scene, tmp_path, "flat")
    np.testing.assert_allclose(flat[on_plane], uv0[on_plane], atol=2e-4)  # the rays agree
    relief = _rendered_uv(_scene(SCALE), tmp_path, "relief")
    low_high = ((0.0 - MIDLEVEL) * SCALE, (1.0 - MIDLEVEL) * SCALE)
    twin = pom_hit(_height_image(), uv0, V, MIDLEVEL, SCALE, 2.0, low_high=low_high)
    inside = on_plane & np.all((twin > 0.01) & (twin < 0.99), axis=1)
    err = np.linalg.norm(relief[inside] - twin[inside], axis=1) * TEXELS
    moved = np.linalg.norm(twin[inside] - uv0[inside], axis=1) * TEXELS
    print(
        f"texels moved: mean {moved.mean():.2f}; GPU vs twin: median {np.median(err):.4f}, "
        f"p90 {np.percentile(err, 90):.4f}, max {err.max():.3f}"
    )
    assert inside.sum() > 2000 and moved.mean() > 1.0  # the relief really moves the uv
    # Measured: max < 1e-3 texel with the height read at the level of the mesh's footprint
    # (level 0 here); 0.46 with its trilinear lookups, 4.7 with the displaced uv's own
    # derivatives (a blurred level along the relief's steps moved their heights).
    assert np.median(err) < 0.01 and np.percentile(err, 90) < 0.05
    assert np.mean(err > 0.5) < 0.03


def test_relief_shadows_gpu_match_twin(tmp_path):
    """parallax_shadow against relief_shadow: the lit plane's light with Self-Shadows Hard and
    Soft (a 12 degree sun) over the same light without, at the twin's hit of each pixel."""
    uv0, V, on_plane = _base_points(_scene(0.0))
    low_high = ((0.0 - MIDLEVEL) * SCALE, (1.0 - MIDLEVEL) * SCALE)
    height = _height_image()
    hit = pom_hit(height, uv0, V, MIDLEVEL, SCALE, 2.0, low_high=low_high)
    hit_height = (bilinear(height, hit) - MIDLEVEL) * SCALE
    sun = np.array((0.0, 0.0, 1.0))
    ax, az = SUN_ROTATION[0], SUN_ROTATION[2]
    L = np.array((0.0, -math.sin(ax), math.cos(ax)))  # the sun's +Z after X, then Z
    L = np.array(
        (L[0] * math.cos(az) - L[1] * math.sin(az), L[0] * math.sin(az) + L[1] * math.cos(az), L[2])
    )
    assert np.linalg.norm(L) > 0.99 and not np.allclose(L, sun)
    inside = on_plane & np.all((hit > 0.02) & (hit < 0.98), axis=1)
    for mode, angle in (("HARD", 0.0), ("SOFT", 12.0)):
        lit = _rendered_light(_scene(SCALE, "NONE", angle), tmp_path, f"none {angle}")
        shadowed = _rendered_light(_scene(SCALE, mode, angle), tmp_path, f"{mode} {angle}")
        spread = math.tan(0.5 * math.radians(angle))
        twin = relief_shadow(
            height,
            hit,
            hit_height,
            np.tile(L, (len(hit), 1)),
            MIDLEVEL,
            SCALE,
            2.0,
            spread=spread,
            soft=mode == "SOFT",
            low_high=low_high,
        )
        keep = inside & (lit > 0.05 * lit.max())
        gpu_shadow = shadowed[keep] / lit[keep]
        err = np.abs(gpu_shadow - twin[keep])
        print(
            f"{mode}: shadowed share GPU {np.mean(gpu_shadow < 0.5):.3f}, twin "
            f"{np.mean(twin[keep] < 0.5):.3f}; |GPU - twin| median {np.median(err):.4f}, "
            f"p90 {np.percentile(err, 90):.4f}, mean {err.mean():.4f}"
        )
        # Measured: 23 / 24 % of the pixels shadowed, GPU and twin; mean |difference| < 1e-4
        # (0.0012 while the height's lookups were trilinear).
        assert 0.05 < np.mean(twin[keep] < 0.5) < 0.95  # the relief shadows itself in part
        assert np.median(err) < 0.01 and err.mean() < 0.01


def _rendered_light(scene, folder, name):
    """(pixels,) the render's green, rows bottom-up as _base_points's."""
    return render_passes(scene, folder, name)["Combined"][::-1, :, 1].reshape(-1)


def test_lookups_of_the_displaced_uv_take_the_meshs_gradients(tmp_path):
    """Explicit gradients: a 32 x 32 checker read at the displaced uv. Where the ray passes
    from one ridge to the next the displaced uv jumps by texels between neighbouring pixels
    (its own derivatives would pick a blurred level there); the lookups take the mesh's uv
    gradients, so wherever the mesh magnifies the checker each pixel is level 0 at its
    displaced uv (the uv render's), jumps included."""
    checker = (np.add.outer(np.arange(CHECKER), np.arange(CHECKER)) % 2).astype(np.float64)
    tall = 3 * SCALE  # ridges that hide each other
    uv = _rendered_uv(_scene(tall), tmp_path, "uv").reshape(SIZE[1], SIZE[0], 2)
    colour = render_passes(_scene(tall, emission=checker), tmp_path, "checker")["Combined"]
    colour = colour[::-1, :, 0]
    uv0, _V, on_plane = _base_points(_scene(0.0))
    mesh_uv = uv0.reshape(SIZE[1], SIZE[0], 2)
    footprint = (
        np.maximum(  # the mesh's texels per pixel along x and y
            np.linalg.norm(np.gradient(mesh_uv, axis=1), axis=2),
            np.linalg.norm(np.gradient(mesh_uv, axis=0), axis=2),
        )
        * 64
    )
    jump = (
        np.maximum(  # the displaced uv's texels between neighbours
            np.linalg.norm(np.gradient(uv, axis=1), axis=2),
            np.linalg.norm(np.gradient(uv, axis=0), axis=2),
        )
        * 64
    )
    inner = on_plane.reshape(SIZE[1], SIZE[0]) & (footprint < 0.7)  # level 0 (lod < -0.5)
    inner[[0, -1], :] = inner[:, [0, -1]] = False
    expected = bilinear(checker, uv.reshape(-1, 2)).reshape(SIZE[1], SIZE[0])
    err = np.abs(colour - expected)[inner]
    jumps = inner & (jump > 1.5)  # an own-derivative level past 0.5: half of level 1
    print(
        f"{inner.sum()} magnified pixels, {jumps.sum()} at jumps: |colour - level 0| max "
        f"{err.max():.4f}, at jumps {np.abs(colour - expected)[jumps].max():.4f}"
    )
    # Measured: 1426 pixels, 98 at jumps (up to 7.8 texels), max error 0.0000; with the
    # displaced uv's own derivatives 0.176 there.
    assert jumps.sum() > 20
    assert err.max() < 0.02
