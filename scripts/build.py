"""Assemble the Lucent extension into exactly one zip in dist/ and validate it with Blender's
own extension tool (blender_ext.py from the bpy package):

    python scripts/build.py            # -> dist/lucent-<version>.zip
"""

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DIST = ROOT / "dist"


def blender_ext_tool() -> Path:
    import importlib.util

    spec = importlib.util.find_spec("bpy")
    if spec is None or spec.origin is None:
        raise SystemExit("the bpy module is not installed in this Python")
    matches = sorted(
        Path(spec.origin).parent.glob("*/scripts/addons_core/bl_pkg/cli/blender_ext.py")
    )
    if not matches:
        raise SystemExit("blender_ext.py not found inside the bpy package")
    return matches[-1]


def stage(folder: Path):
    """The extension's layout: manifest and package code at the top, shaders/ beside it."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copy2(ROOT / "blender_manifest.toml", folder / "blender_manifest.toml")
    for item in (ROOT / "addon").iterdir():
        if item.is_dir():
            shutil.copytree(item, folder / item.name, ignore=ignore)
        elif item.suffix == ".py":
            shutil.copy2(item, folder / item.name)
    shutil.copytree(ROOT / "shaders", folder / "shaders", ignore=ignore)


def build() -> Path:
    tool = blender_ext_tool()
    DIST.mkdir(exist_ok=True)
    for old in DIST.glob("*.zip"):
        old.unlink()
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "lucent"
        source.mkdir()
        stage(source)
        subprocess.run(
            [
                sys.executable,
                str(tool),
                "build",
                "--source-dir",
                str(source),
                "--output-dir",
                str(DIST),
            ],
            check=True,
        )
    zips = list(DIST.glob("*.zip"))
    if len(zips) != 1:
        raise SystemExit(f"expected one zip in {DIST}, found {len(zips)}")
    subprocess.run([sys.executable, str(tool), "validate", str(zips[0])], check=True)
    return zips[0]


if __name__ == "__main__":
    print(build())
