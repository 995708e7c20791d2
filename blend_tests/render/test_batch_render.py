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
