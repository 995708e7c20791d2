"""Shadow maps as tiles of the atlas's pages (core/shadows/atlas_tiles.py; Render > Shadows >
Resolution): a map in a tile beside others is the map of that size alone, and lights past
the old 48 layers cast their shadows."""

import json

import bpy

from devkit import builders as b
from devkit.many_lights_scene import build as build_many_lights
from devkit.render_io import render_passes


def _ground_under_lights(size):
    """A 12 m ground the camera sees and four cubes it does not (Ray Visibility > Camera off:
    they cast, they are no receivers), so every cube face that sees the ground fits its
    texels to the same receiver and gets the same tile size; a point light over them."""
    scene = b.empty_scene(size, size)
    material = b.diffuse_material()
    b.add_plane(size=12.0, material=material)
    for k, (x, y) in enumerate([(1.5, 0.0), (-1.5, 0.5), (0.0, 1.6), (0.3, -1.4)]):
        cube = b.add_cube(size=0.6, location=(x, y, 0.6), material=material, name=f"Cube{k}")
        cube.visible_camera = False
    b.add_light("POINT", energy=600.0, location=(0.0, 0.0, 2.0), shadow_soft_size=0.1, name="Point")
    eye = (0.0, -6.0, 20.0)
    b.add_camera(location=eye, rotation=b.look_at_rotation(eye), lens=100.0)
    scene.lucent.aa_samples = 4
    return scene


def _last_stats(path):
    return json.loads(path.read_text().splitlines()[-1])


def test_a_fitted_map_is_the_map_of_that_size(tmp_path, monkeypatch):
    stats = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats))
    scene = _ground_under_lights(256)
    scene.lucent.shadow_map_size = "4096"
    scene.lucent.shadow_resolution = "SCREEN"
    fitted_image = render_passes(scene, tmp_path, "fitted")["Combined"]
    fitted = _last_stats(stats)
    sizes = {t[3] for t in fitted["shadow_tiles"] if t[3]}
    assert len(sizes) == 1 and [t[3] for t in fitted["shadow_tiles"]].count(0) == 1  # up: none
    (size,) = sizes
    assert 512 <= size < 4096 and fitted["shadow_page_size"] == size  # no 4096² pages
    scene.lucent.shadow_resolution = "FIXED"
    scene.lucent.shadow_map_size = str(size)
    assert (render_passes(scene, tmp_path, "fixed")["Combined"] == fitted_image).all()
    scene.lucent.shadow_map_size = "4096"
    finer = render_passes(scene, tmp_path, "finer")["Combined"]
    assert abs(finer - fitted_image).max() > 0.01  # the test sees the map's size at all


def test_maps_packed_into_one_page_are_each_light_alone(tmp_path, monkeypatch):
    """A point light 8 m up asks for a 1024² face; the low light's faces, 512² each, share
    pages of 1024² beside one another (alone, each is a page of its own): the frame is the
    sum of each light shadowed alone (shading adds the lights: both = each alone summed,
    less neither), so no tap of a map reads a neighbour's texels, seams included."""
    stats = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats))
    scene = _ground_under_lights(192)
    b.add_light("POINT", energy=900.0, location=(0.5, 0.8, 8.0), shadow_soft_size=0.1, name="High")
    scene.lucent.shadow_resolution = "SCREEN"
    lights = [bpy.data.objects[name].data for name in ("Point", "High")]

    def render(label, shadowed):
        for light in lights:
            light.use_shadow = light.name in shadowed
        return render_passes(scene, tmp_path, label)["Combined"][..., :3]

    both = render("both", {"Point", "High"})
    tiles = _last_stats(stats)["shadow_tiles"]
    low = [t for t in tiles[:6] if t[3]]
    assert {t[3] for t in low} == {512} and max(t[3] for t in tiles[6:]) == 1024
    assert len({t[0] for t in low}) < len(low)  # the low light's faces side by side in a page
    none = render("none", set())
    alone = [render(light.name, {light.name}) for light in lights]
    assert abs(both - (alone[0] + alone[1] - none)).max() < 1e-5 * both.max()
    for image in alone:  # each light's shadow is in the frame at all
        assert (none - image).max() > 0.01 * none.max()


def test_lights_past_48_maps_cast_their_shadows(tmp_path, monkeypatch):
    """Ten shadowed point lights ask for 60 cube faces: the old atlas of 48 layers left the
    ninth and tenth unshadowed; now every face that sees a caster is a tile."""
    stats = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats))
    scene = b.empty_scene(96, 64)
    build_many_lights(scene, 10, 10)
    scene.lucent.aa_samples = 1
    # Fitted to 96 x 64 pixels the faces are small, so no light's tiles change with another's
    # shadow (at Map Size, 50 faces that see casters would be halved to fit 48 pages).
    scene.lucent.shadow_resolution = "SCREEN"
    shadowed = render_passes(scene, tmp_path, "shadowed")["Combined"][..., :3]
    tiles = _last_stats(stats)["shadow_tiles"]
    assert len(tiles) == 60
    bpy.data.objects["L9"].data.use_shadow = False
    unshadowed = render_passes(scene, tmp_path, "unshadowed")["Combined"][..., :3]
    assert (unshadowed - shadowed).max() > 1e-3  # the tenth light's shadow is there
    assert (unshadowed - shadowed).min() >= 0.0  # and nothing else changed
