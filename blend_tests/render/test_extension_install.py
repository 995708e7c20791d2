"""The path a user takes: build the zip, "Install from Disk" into a temporary user profile,
enable, render. Runs in a subprocess because BLENDER_USER_RESOURCES is read at start-up."""

import json
import math
import os
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_build_gives_one_valid_zip():
    result = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "build.py")], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stdout + result.stderr
    zips = list((ROOT / "dist").glob("*.zip"))
    assert len(zips) == 1
    names = zipfile.ZipFile(zips[0]).namelist()
    assert "blender_manifest.toml" in names and "__init__.py" in names
    assert "shaders/surface/surface_frag.glsl" in names
    assert not any("__pycache__" in n for n in names)
    manifest = zipfile.ZipFile(zips[0]).read("blender_manifest.toml").decode()
    assert 'blender_version_min = "4.2.0"' in manifest


def test_installed_zip_renders(tmp_path):
    subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "build.py")], check=True, capture_output=True
    )
    zip_path = next((ROOT / "dist").glob("*.zip"))
    env = dict(os.environ, BLENDER_USER_RESOURCES=str(tmp_path / "profile"))
    result = subprocess.run(
        [
            sys.executable,
            str(ROOT / "blend_tests" / "render" / "install_and_render.py"),
            str(zip_path),
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    lines = [ln for ln in result.stdout.splitlines() if ln.startswith("RESULT ")]
    assert lines, result.stdout[-3000:] + result.stderr[-3000:]
    # A farm marks a job whose process crashes at exit as failed (this was a segfault, 139),
    # and Lucent frees every GPU object it made before Blender shuts down.
    assert result.returncode == 0, result.stderr[-3000:]
    assert "Not freed memory blocks" not in result.stdout + result.stderr
    data = json.loads(lines[-1][len("RESULT ") :])
    assert data["enabled"]
    # The installed copy, not the source tree, did the rendering.
    assert str(tmp_path / "profile") in data["module_file"]
    expected = 0.5 * 2.0 / math.pi  # albedo * sun irradiance / pi
    assert abs(data["center"][0] - expected) < 1e-4 * expected * 10
    assert data["center"][3] == 1.0
