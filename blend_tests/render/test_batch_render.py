"""scripts/render.py: the bpy-module twin of `blender -b FILE -E LUCENT -a`."""

import subprocess
import sys
from pathlib import Path

import bpy
import numpy as np

from devkit.builders import add_camera, add_cube, add_light, add_plane, diffuse_material

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "render.py"


def _run(*args):
    result = subprocess.run(
        [sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True, timeout=300
    )
    return result.returncode, result.stdout, result.stderr


def _load_pixels(path):
    image = bpy.data.images.load(str(path))
    width, height = image.size
    pixels = np.empty(width * height * 4, np.float32)
    image.pixels.foreach_get(pixels)
    bpy.data.images.remove(image)
    return pixels.reshape(height, width, 4)


def test_blend_file_frame_range(scene, tmp_path):
    add_plane(size=4.0, material=diffuse_material())
    cube = add_cube(material=diffuse_material("Red", (0.8, 0.1, 0.1)))
    cube.location = (-1, 0, 0.5)
    cube.keyframe_insert("location", frame=1)
    cube.location = (1, 0, 0.5)
    cube.keyframe_insert("location", frame=3)
    add_light("SUN", energy=3.0)
    add_camera(location=(0, 0, 6), ortho_scale=4.0)
    scene.render.resolution_x, scene.render.resolution_y = 48, 32
    blend = tmp_path / "anim.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend))
    code, out, err = _run(blend, "--frames", "1-3", "--out", tmp_path / "frames")
    assert code == 0, out + err
    lines = [ln for ln in out.splitlines() if ln.startswith("frame ")]
    assert [ln.split()[1] for ln in lines] == ["1", "2", "3"] and "(3/3)" in lines[-1]
    first, last = (_load_pixels(tmp_path / "frames" / f"anim_{f:04d}.png") for f in (1, 3))
    assert first.shape == (32, 48, 4)
    # The red cube moved from the left half to the right half.
    red = lambda img, cols: (img[:, cols, 0] - img[:, cols, 1]).mean()  # noqa: E731
    assert red(first, slice(0, 24)) > red(first, slice(24, 48)) + 0.05
    assert red(last, slice(24, 48)) > red(last, slice(0, 24)) + 0.05


def test_demo_scene_renders(tmp_path):
    code, out, err = _run("--demo", "--out", tmp_path)
    assert code == 0, out + err
    # Lucent unregisters at exit and frees every GPU object while Blender still can.
    assert "Not freed memory blocks" not in out + err
    image = _load_pixels(tmp_path / "demo_0001.png")
    assert image.shape == (540, 960, 4)
    assert image[..., :3].std() > 0.1  # objects, ground and sky, not a flat frame


def test_missing_file_is_a_clear_error(tmp_path):
    code, out, err = _run(tmp_path / "nope.blend")
    assert code != 0 and "is not a file" in err


def _saved_scene(scene, tmp_path, *, camera=True):
    """A 16 x 16 scene, frames 1 to 5 by 2, written to //seq/shot_## as PNG; saved."""
    add_plane(size=4.0, material=diffuse_material())
    add_light("SUN", energy=3.0)
    if camera:
        add_camera(location=(0, 0, 6), ortho_scale=4.0)
    scene.render.resolution_x = scene.render.resolution_y = 16
    scene.frame_start, scene.frame_end, scene.frame_step = 1, 5, 2
    scene.render.filepath = "//seq/shot_##"
    scene.render.image_settings.file_format = "PNG"
    blend = tmp_path / "shot.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend))
    return blend


def test_the_scenes_range_step_and_output_path_by_default(scene, tmp_path):
    """Like `blender -b FILE -a`: Frame Start to End by Step, to the scene's output path with
    its # padding; a progress line a frame with what remains, and a summary."""
    blend = _saved_scene(scene, tmp_path)
    code, out, err = _run(blend)
    assert code == 0, out + err
    assert sorted(p.name for p in (tmp_path / "seq").iterdir()) == [
        "shot_01.png",
        "shot_03.png",
        "shot_05.png",
    ]
    lines = [ln for ln in out.splitlines() if ln.startswith("frame ")]
    assert [ln.split()[1] for ln in lines] == ["1", "3", "5"] and all("left" in ln for ln in lines)
    assert "rendered 3 of 3 frames" in out
    code, out, err = _run(blend, "--frame", "3", "--out", tmp_path / "one")
    assert code == 0 and [p.name for p in (tmp_path / "one").iterdir()] == ["shot_0003.png"]


def test_overwrite_off_skips_what_another_machine_holds(scene, tmp_path):
    """Overwrite off and Placeholders on (a farm splitting a range): a frame whose file
    exists, even the empty placeholder of a machine still rendering it, is skipped."""
    scene.render.use_overwrite, scene.render.use_placeholder = False, True
    blend = _saved_scene(scene, tmp_path)
    (tmp_path / "seq").mkdir()
    (tmp_path / "seq" / "shot_03.png").touch()  # another machine's placeholder
    code, out, err = _run(blend)
    assert code == 0, out + err
    assert "frame 3 (2/3)" in out and "skipped" in out and "1 skipped" in out
    assert (tmp_path / "seq" / "shot_03.png").stat().st_size == 0
    assert (tmp_path / "seq" / "shot_05.png").stat().st_size > 0


def test_a_failing_frame_sets_the_exit_status(scene, tmp_path):
    """No camera: every frame fails, each says why, the summary lists them, exit status 1."""
    blend = _saved_scene(scene, tmp_path, camera=False)
    code, out, _err = _run(blend)
    assert code == 1
    assert out.count("FAILED") >= 3 and "0 of 3 frames" in out and "FAILED: 1, 3, 5" in out
    assert not (tmp_path / "seq").exists() or not any((tmp_path / "seq").iterdir())
