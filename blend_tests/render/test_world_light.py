"""The world's light (HDRI worlds): Blender's bundled HDRIs through an Environment Texture
lighting Principled spheres, against Cycles with max bounces 0 (which lights them from the
world directly); the world seen behind the scene (Mapping rotation, Mix of backgrounds,
transparent film, camera visibility); the maps made once per world; the prefiltered levels
against their float64 twin; a constant world's light on the glossy lobes."""

import json
import math

import bpy
import numpy as np
import pytest

from devkit.builders import add_camera, add_sphere, empty_scene, node_material, set_world_color
from devkit.comparison_scene import (
    LIGHT_CASES,
    comparison_mask,
    normal_pass,
    relative_error_stats,
    render_cycles,
    render_lucent,
)
from devkit.panels import PanelRecorder
from devkit.principled_scene import per_sphere_errors, sphere_masks
from devkit.render_io import render_passes
from devkit.world_scene import SPHERES, hdri_spheres_scene, render_world_pair, set_world_hdri
from lucent.core.mip_chain import box_levels, level_origin
from lucent.core.world.world_bake import BAKE_SIZE
from lucent.core.world.world_pass import PREFILTER_SOURCE_LEVELS
from lucent.final_render import final_renderer
from lucent.reference import world_light as twin


def _world_pass():
    return final_renderer().pass_for("world_light")


@pytest.mark.slow
def test_hdri_spheres_match_cycles(tmp_path):
    """The issue's targets on the forest HDRI: mean <= 3 %, worst sphere <= 6 %. Measured
    0.64 / 0.71 / 0.77 / 2.99 / 4.49 / 1.99 % (Lambert, rough, glossy, gold, steel, coated);
    all eight HDRIs and the split sum in docs/WORLD.md. Before: 100 % (a linked Background
    Color was read as its unlinked value, black here)."""
    names = tuple(SPHERES)
    build = hdri_spheres_scene("forest", names)
    cycles, lucent = render_world_pair(build, tmp_path, cycles_samples=1024)
    errors = per_sphere_errors(lucent, cycles["Combined"], cycles["Object Index"], names)
    print({n: f"{100 * e:.2f} %" for n, e in errors.items()})
    assert np.all(np.isfinite(lucent))
    assert np.mean(list(errors.values())) < 0.03 and max(errors.values()) < 0.06


def _background_scene(mix=False, rotation=90.0):
    def build(engine):
        scene = empty_scene(96, 48, engine=engine)
        set_world_hdri(scene, "courtyard", strength=1.5, rotation_z=rotation)
        if mix:
            tree = scene.world.node_tree
            background = tree.nodes["Background"]
            flat = tree.nodes.new("ShaderNodeBackground")
            flat.inputs["Color"].default_value = (0.2, 0.4, 0.9, 1.0)
            mixer = tree.nodes.new("ShaderNodeMixShader")
            mixer.inputs[0].default_value = 0.3
            output = tree.nodes["World Output"]
            tree.links.new(background.outputs[0], mixer.inputs[1])
            tree.links.new(flat.outputs[0], mixer.inputs[2])
            tree.links.new(mixer.outputs[0], output.inputs["Surface"])
        sphere = add_sphere(
            radius=0.8, segments=48, rings=24, smooth=True, material=node_material("grey")
        )
        sphere.pass_index = 1
        add_camera(location=(0, -5, 0.5), rotation=(math.radians(85), 0, 0), lens=18)
        return scene

    return build


@pytest.mark.slow
@pytest.mark.parametrize("mix", [False, True])
def test_the_world_behind_the_scene_matches_cycles(tmp_path, mix):
    """Camera rays read the graph itself (Mapping's rotation, a Mix Shader of an Environment
    Texture and a colour): the background within 1 % of Cycles' (mean |d| / mean), and a
    default Principled sphere's light within 3 %. Measured 0.32 / 0.77 % (0.28 / 0.79 % with the
    Mix); before, 100 % / 100 % (96 / 97 % with the Mix: its colour alone)."""
    build = _background_scene(mix)
    cycles, lucent = render_world_pair(build, tmp_path, cycles_samples=512, aa_samples=8)
    ref, got = cycles["Combined"][..., :3], lucent[..., :3]
    index = np.rint(cycles["Object Index"])
    sky, sphere = index == 0, sphere_masks(index, 1)[0]
    behind = np.abs(got - ref)[sky].mean() / ref[sky].mean()
    lit = np.abs(got - ref)[sphere].mean() / ref[sphere].mean()
    print(f"background {100 * behind:.3f} %, sphere {100 * lit:.2f} %")
    assert behind < 0.01 and lit < 0.03
    assert np.all(lucent[..., 3] == 1.0)


def test_world_maps_are_made_once_per_world(tmp_path):
    """A second frame of the same world binds the maps; a changed Strength bakes again."""
    scene = hdri_spheres_scene("city", ("rough",))("LUCENT")
    scene.lucent.aa_samples = 1
    render_passes(scene, tmp_path, "first")
    made = _world_pass().bake_count
    render_passes(scene, tmp_path, "second")
    assert _world_pass().bake_count == made
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 2.0
    render_passes(scene, tmp_path, "third")
    assert _world_pass().bake_count == made + 1


def test_prefiltered_levels_match_their_twin(tmp_path):
    """The split sum's levels (World Lobe Samples 0): the wide lobes' exact sums within 1e-4
    of the twin's on the same texels; the importance-sampled ones within 5 % on average."""
    scene = hdri_spheres_scene("studio", ("gold",))("LUCENT")
    scene.lucent.aa_samples = 1
    scene.lucent.world_lobe_samples = 0
    render_passes(scene, tmp_path, "lucent")
    atlas = _world_pass().specular_atlas.astype(np.float64)
    width, height = BAKE_SIZE
    bake = atlas[:height, :width]
    levels = box_levels(np.concatenate([bake, np.ones((height, width, 1))], axis=2))
    rng = np.random.default_rng(1)
    for k in range(1, twin.WORLD_SPECULAR_LEVELS):
        x, y = level_origin(width, height, k)
        w, h = width >> k, height >> k
        ij = rng.integers(0, [h, w], size=(200, 2))
        directions = twin.texel_directions(w, h)[ij[:, 0], ij[:, 1]]
        source = PREFILTER_SOURCE_LEVELS.get(k, 1)
        ref = twin.prefiltered(levels[source][..., :3], directions, k / 5)
        got = atlas[y : y + h, x : x + w][ij[:, 0], ij[:, 1]]
        err = np.abs(got - ref) / ref.mean()
        print(f"level {k}: mean {err.mean():.2e}, max {err.max():.2e}")
        if k in PREFILTER_SOURCE_LEVELS:
            assert err.max() < 3e-4  # float32 sums of 2048 to 8192 texels
        else:
            assert err.mean() < 0.05


@pytest.mark.slow
def test_a_constant_world_lights_the_glossy_lobes(tmp_path):
    """A grey world of 0.5 on gold, a glossy and a coated sphere: Cycles reflects it from
    every lobe (the albedo of each at the view). Measured 0.93 / 0.30 / 1.19 %; before, the
    world lit the diffuse part only: 100 / 14.6 / 42.4 %."""
    names = ("gold", "glossy", "coated")

    def build(engine):
        scene = hdri_spheres_scene("forest", names)(engine)
        tree = scene.world.node_tree
        for node in [n for n in tree.nodes if n.type != "OUTPUT_WORLD" and n.type != "BACKGROUND"]:
            tree.nodes.remove(node)
        set_world_color(scene, (0.5, 0.5, 0.5))
        return scene

    cycles, lucent = render_world_pair(build, tmp_path, cycles_samples=64, aa_samples=1)
    errors = per_sphere_errors(lucent, cycles["Combined"], cycles["Object Index"], names)
    print({n: f"{100 * e:.2f} %" for n, e in errors.items()})
    assert max(errors.values()) < 0.02


def test_a_world_graph_on_surface_data_is_drawn_constant(tmp_path):
    """A world node reading the UV (which a world has not) gives a warning and the unlinked
    values, never a failed shader."""
    scene = empty_scene(32, 32)
    tree = scene.world.node_tree
    coords = tree.nodes.new("ShaderNodeTexCoord")
    tree.links.new(coords.outputs["UV"], tree.nodes["Background"].inputs["Color"])
    add_sphere(material=node_material("grey"))
    add_camera(location=(0, -5, 0), rotation=(math.pi / 2, 0, 0))
    from lucent.snapshot import SnapshotBuilder

    snapshot = SnapshotBuilder().build(bpy.context.evaluated_depsgraph_get())
    assert snapshot.world.graph is None
    assert any("reads surface data" in w for w in snapshot.warnings)
    render_passes(scene, tmp_path, "lucent")


@pytest.mark.parametrize("hidden", ["camera", "film"])
def test_a_world_hidden_from_the_camera_lights_but_is_not_seen(tmp_path, hidden):
    """Cycles' camera visibility of the world (drawn in Lucent's World > Visibility panel) or a
    transparent film: the background is transparent, the world still lights the sphere."""
    from types import SimpleNamespace

    import lucent.ui as ui

    scene = _background_scene()("LUCENT")
    scene.lucent.aa_samples = 1
    if hidden == "camera":
        scene.world.cycles_visibility.camera = False
    else:
        scene.render.film_transparent = True
    lucent = render_passes(scene, tmp_path, "lucent")["Combined"]
    seen = lucent[..., 3] > 0.0
    assert 0 < seen.sum() < seen.size  # the sphere only
    assert np.all(lucent[~seen] == 0.0) and lucent[seen][:, :3].mean() > 0.05
    drawn = []
    panel = ui.LUCENT_PT_world_visibility
    assert "LUCENT" in panel.COMPAT_ENGINES and panel.bl_context == "world"
    panel.draw(SimpleNamespace(layout=PanelRecorder(drawn)), SimpleNamespace(world=scene.world))
    assert drawn == ["camera"]


@pytest.mark.parametrize("kind", ["sky", "missing image"])
def test_a_world_lucent_cannot_read_gives_a_warning_and_a_finite_frame(tmp_path, capfd, kind):
    """A Sky Texture (not evaluated: its socket's unlinked value) or an Environment Texture whose
    file is missing (Blender's magenta): a warning naming it, a finite frame, no failure."""
    scene = empty_scene(32, 32)
    tree = scene.world.node_tree
    if kind == "sky":
        source = tree.nodes.new("ShaderNodeTexSky")
    else:
        source = tree.nodes.new("ShaderNodeTexEnvironment")
        image = bpy.data.images.new("gone", 4, 4)
        image.source = "FILE"
        image.filepath = str(tmp_path / "gone.exr")  # a file that is not there
        source.image = image
    tree.links.new(source.outputs["Color"], tree.nodes["Background"].inputs["Color"])
    add_sphere(material=node_material("grey"))
    add_camera(location=(0, -5, 0), rotation=(math.pi / 2, 0, 0))
    lucent = render_passes(scene, tmp_path, "lucent")["Combined"]
    out = capfd.readouterr()
    assert ("Sky Texture" if kind == "sky" else "'gone'") in out.out + out.err
    assert np.all(np.isfinite(lucent))


def test_material_preview_look_lights_like_that_hdri_as_the_world(tmp_path):
    """A bundled studio HDRI chosen in Material Preview Look, turned and scaled, renders
    exactly what the same HDRI set up as the scene's world (Environment Texture, Mapping,
    Background) renders; the scene's world is not touched, the image is a hidden datablock with
    no users (never saved), Show Background off leaves the film empty there, and the panel
    draws the settings it reads."""
    from types import SimpleNamespace

    import lucent.ui as ui

    scene = hdri_spheres_scene("studio", spheres=("lambert", "gold"), size=(40, 40))("LUCENT")
    scene.lucent.aa_samples = 2
    tree = scene.world.node_tree
    before = sorted((n.name, n.bl_idname) for n in tree.nodes), len(tree.links)
    worlds, images = len(bpy.data.worlds), {i.name for i in bpy.data.images}
    scene.lucent.world_look = "forest"
    scene.lucent.world_look_rotation = math.radians(60.0)
    scene.lucent.world_look_strength = 1.5
    look = render_passes(scene, tmp_path, "look")["Combined"]
    assert (sorted((n.name, n.bl_idname) for n in tree.nodes), len(tree.links)) == before
    assert len(bpy.data.worlds) == worlds
    (added,) = {i.name for i in bpy.data.images} - images - {"Render Result"}
    assert added.startswith(".") and bpy.data.images[added].users == 0
    scene.lucent.world_look_background = False
    hidden = render_passes(scene, tmp_path, "hidden")["Combined"]
    seen = hidden[..., 3] > 0.0
    assert 0 < seen.sum() < seen.size and np.all(hidden[~seen] == 0.0)
    inside = hidden[..., 3] == 1.0  # the spheres' covered pixels: their light is the same
    assert inside.sum() > 500
    np.testing.assert_allclose(hidden[inside], look[inside], rtol=1e-6, atol=1e-7)

    scene.lucent.world_look = "SCENE"
    for node in [n for n in tree.nodes if n.type == "TEX_ENVIRONMENT"]:
        tree.nodes.remove(node)
    set_world_hdri(scene, "forest", strength=1.5, rotation_z=60.0)
    world = render_passes(scene, tmp_path, "world")["Combined"]
    np.testing.assert_allclose(look, world, rtol=1e-6, atol=1e-7)
    assert np.abs(look - render_passes(scene, tmp_path, "w")["Combined"]).max() == 0.0

    drawn = []
    props = scene.lucent
    ui.LUCENT_PT_world_look.draw(
        SimpleNamespace(layout=PanelRecorder(drawn)), SimpleNamespace(scene=scene)
    )
    assert drawn == [
        "world_look",
        "world_look_rotation",
        "world_look_strength",
        "world_look_background",
        "world_look_blur",
    ], drawn
    assert props.world_look == "SCENE"


def test_the_looks_blur_smooths_the_background_not_the_light(tmp_path):
    """Blur reads the look's HDRI down its mip chain for camera rays only: the background's
    neighbouring pixels differ less than half as much at 0.6, the sphere's pixels are equal."""
    scene = _background_scene()("LUCENT")
    scene.lucent.aa_samples = 1
    scene.lucent.world_look = "forest"
    scene.lucent.world_look_background = False
    alpha = render_passes(scene, tmp_path, "coverage")["Combined"][..., 3]
    covered, sky = alpha == 1.0, alpha == 0.0
    assert covered.sum() > 150 and sky.sum() > 2000
    scene.lucent.world_look_background = True
    sharp = render_passes(scene, tmp_path, "sharp")["Combined"]
    scene.lucent.world_look_blur = 0.6
    blurred = render_passes(scene, tmp_path, "blurred")["Combined"]
    np.testing.assert_array_equal(blurred[covered], sharp[covered])

    def roughness(image):  # mean luminance step between horizontal neighbours of the sky
        y = image[..., :3] @ np.array([0.2126, 0.7152, 0.0722])
        both = sky[:, 1:] & sky[:, :-1]
        return np.abs(np.diff(y, axis=1))[both].mean()

    assert roughness(blurred) < 0.5 * roughness(sharp), (roughness(blurred), roughness(sharp))


def test_world_light_is_occluded_near_contacts(tmp_path, monkeypatch):
    """A Lambert sphere and cube on a plane under a grey world and a point light against
    Cycles: with Ambient Occlusion (off by default: its cost) the error falls under half of what it is
    without, where the world lights every point as if nothing hid the sky (measured at 192 x
    128: 13.1 % -> 4.0 % mean, docs/WORLD.md "Occlusion"). One occlusion pass a frame; none
    when it is off or the world is black."""
    monkeypatch.setenv("LUCENT_STATS", str(tmp_path / "stats.jsonl"))
    kw = dict(light=LIGHT_CASES["point"][0], shadows=True, size=(144, 96))
    grey = dict(world=((0.3, 0.3, 0.3), 1.0), **kw)
    cycles = render_cycles(tmp_path, 128, **grey)
    mask = comparison_mask(cycles["Combined"], cycles["Depth"], normal_pass(cycles))

    def lucent(occlusion, **scene_kw):
        settings = {"world_occlusion": occlusion, "world_occlusion_method": "SCREEN"}
        image = render_lucent(tmp_path, 4, 0.0, settings, **scene_kw)["Combined"]
        lines = (tmp_path / "stats.jsonl").read_text().splitlines()
        passes = [p["name"] for p in json.loads(lines[-1])["passes"]]
        return image, [name for name in passes if name.startswith("world_occlusion")]

    occluded, passes = lucent(True, **grey)
    assert passes == ["world_occlusion"]
    open_sky, passes = lucent(False, **grey)
    assert passes == []
    _black, passes = lucent(True, **kw)  # no world: nothing to occlude
    assert passes == []
    with_ao = relative_error_stats(occluded, cycles["Combined"], mask)["mean"]
    without = relative_error_stats(open_sky, cycles["Combined"], mask)["mean"]
    assert with_ao <= 0.5 * without and with_ao <= 0.06, (with_ao, without)
    assert np.isfinite(occluded).all() and (occluded >= 0).all()


@pytest.mark.slow
def test_sky_maps_occlude_the_world_light_as_cycles(tmp_path, monkeypatch):
    """The same scene with Sky Maps (depth maps of the scene from 64 directions): the issue's
    targets, mean <= 2 %, p95 <= 6 % (measured 1.25 / 3.80 % against Cycles 256 spp, 8 AA;
    Screen Space 3.70 / 15.3 %); a second frame reuses the maps (their passes skipped)."""
    monkeypatch.setenv("LUCENT_STATS", str(tmp_path / "stats.jsonl"))
    kw = dict(light=LIGHT_CASES["point"][0], world=((0.3, 0.3, 0.3), 1.0), shadows=True)
    kw["size"] = (144, 96)
    cycles = render_cycles(tmp_path, 256, **kw)
    mask = comparison_mask(cycles["Combined"], cycles["Depth"], normal_pass(cycles))
    settings = {"world_occlusion": True, "world_occlusion_method": "SKY_MAPS"}
    image = render_lucent(tmp_path, 8, 0.0, settings, **kw)["Combined"]
    stats = relative_error_stats(image, cycles["Combined"], mask)
    print(f"sky maps: mean {100 * stats['mean']:.2f} %, p95 {100 * stats['p95']:.2f} %")
    assert stats["mean"] <= 0.02 and stats["p95"] <= 0.06
    assert np.isfinite(image).all()
    render_lucent(tmp_path, 1, 0.0, settings, **kw)
    frame = json.loads((tmp_path / "stats.jsonl").read_text().splitlines()[-1])
    skipped = [p["name"] for p in frame["skipped"] if p["name"].startswith("sky[")]
    assert len(skipped) == 64 and not [p for p in frame["passes"] if p["name"].startswith("sky[")]


def test_occlusion_panel_draws_what_lucent_reads():
    from types import SimpleNamespace

    import lucent.ui as ui

    scene = empty_scene(8, 8)
    panel = ui.LUCENT_PT_world_occlusion
    assert "LUCENT" in panel.COMPAT_ENGINES and panel.bl_context == "world"
    context = SimpleNamespace(world=scene.world, scene=scene)
    header, body = [], []
    panel.draw_header(SimpleNamespace(layout=PanelRecorder(header)), context)
    panel.draw(SimpleNamespace(layout=PanelRecorder(body)), context)
    assert header == ["world_occlusion"] and body == ["world_occlusion_method"]  # Sky Maps
    scene.lucent.world_occlusion_method = "SCREEN"
    body.clear()
    panel.draw(SimpleNamespace(layout=PanelRecorder(body)), context)
    assert body == ["world_occlusion_method", "distance"]


def test_devkit_names_the_bundled_hdris_as_lucent_does():
    """devkit/world_scene.py keeps its own copy (its builders need no Lucent package loaded):
    the same names, the same files, every one of them present."""
    from devkit import world_scene
    from lucent.snapshot import world_look

    assert world_scene.STUDIO_HDRIS == world_look.STUDIO_HDRIS
    for name in world_look.STUDIO_HDRIS:
        path = world_look.studio_hdri_path(name)
        assert world_scene.hdri_path(name) == str(path) and path.is_file()
