"""Run in a fresh Python (BLENDER_USER_RESOURCES set by the caller): install the extension zip
the way "Install from Disk" does, enable it, render a sun-lit plane and print the pixel."""

import json
import sys
from pathlib import Path

import bpy

zip_path, out_dir = Path(sys.argv[1]), Path(sys.argv[2])
bpy.ops.extensions.package_install_files(
    filepath=str(zip_path), repo="user_default", enable_on_install=True
)
import addon_utils  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from devkit.builders import (  # noqa: E402
    add_camera,
    add_light,
    add_plane,
    diffuse_material,
    empty_scene,
)

scene = empty_scene(32, 32)
add_plane(size=4.0, material=diffuse_material(color=(0.5, 0.5, 0.5)))
add_light("SUN", energy=2.0)
add_camera(location=(0, 0, 5), ortho_scale=2.0)
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"
scene.render.filepath = str(out_dir / "installed.exr")
bpy.ops.render.render(write_still=True)
image = bpy.data.images.load(str(out_dir / "installed.exr"))
pixels = list(image.pixels[:])
module = sys.modules["bl_ext.user_default.lucent"]
print(
    "RESULT "
    + json.dumps(
        {
            "enabled": addon_utils.check("bl_ext.user_default.lucent")[1],
            "module_file": module.__file__,
            "center": pixels[(16 * 32 + 16) * 4 : (16 * 32 + 16) * 4 + 4],
        }
    )
)
