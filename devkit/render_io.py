"""Render the current scene and read every pass back as float32 arrays (top row first)."""

from pathlib import Path

import bpy
import numpy as np
import OpenEXR


def prepare_output(scene, folder, name="render") -> Path:
    """Point the scene's output at a 32-bit multilayer EXR `folder/name`."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    settings = scene.render.image_settings
    if hasattr(settings, "media_type"):
        settings.media_type = "MULTI_LAYER_IMAGE"  # Blender 5.0: multilayer EXR
    settings.file_format = "OPEN_EXR_MULTILAYER"
    settings.color_depth = "32"
    settings.exr_codec = "NONE"
    for old in folder.glob(f"{name}*.exr"):
        old.unlink()
    scene.render.filepath = str(folder / name)
    return folder


def read_output(folder, name="render") -> dict:
    files = sorted(Path(folder).glob(f"{name}*.exr"))
    if not files:
        raise AssertionError("the render wrote no file")
    return read_multilayer_exr(files[-1])


def render_passes(scene, folder, name="render") -> dict:
    """Render `scene` to a 32-bit multilayer EXR in `folder`; returns {pass: array}.

    Combined is (height, width, 4); one-channel passes (Depth) are (height, width).
    """
    prepare_output(scene, folder, name)
    bpy.ops.render.render(write_still=True)
    return read_output(folder, name)


# Blender 4.x names some passes by their short EXR names; 5.0 by their UI names.
LEGACY_PASS_NAMES = {
    "IndexOB": "Object Index",
    "IndexMA": "Material Index",
    "Env": "Environment",
    "AO": "Ambient Occlusion",
    "DiffCol": "Diffuse Color",
    "Emit": "Emission",
    "DiffDir": "Diffuse Direct",
    "GlossCol": "Glossy Color",
    "GlossDir": "Glossy Direct",
}


def read_multilayer_exr(path) -> dict:
    # Blender 5.0 writes each pass as its own part of a multi-part EXR; 4.x one part.
    exr = OpenEXR.File(str(path), separate_channels=True)
    channels = {name: ch for part in exr.parts for name, ch in part.channels.items()}
    passes = {}
    for full_name, channel in channels.items():
        parts = full_name.split(".")
        pass_name, component = (parts[-2], parts[-1]) if len(parts) >= 2 else (parts[0], "V")
        pass_name = LEGACY_PASS_NAMES.get(pass_name, pass_name)
        passes.setdefault(pass_name, {})[component] = np.asarray(channel.pixels, np.float32)
    out = {}
    for pass_name, comps in passes.items():
        if set(comps) >= {"R", "G", "B", "A"}:
            out[pass_name] = np.stack([comps[c] for c in "RGBA"], axis=-1)
        elif set(comps) >= {"r", "g", "b", "a"}:  # Cryptomatte's, lowercase as Cycles names them
            out[pass_name] = np.stack([comps[c] for c in "rgba"], axis=-1)
        elif set(comps) >= {"R", "G", "B"}:
            out[pass_name] = np.stack([comps[c] for c in "RGB"], axis=-1)
        elif set(comps) >= {"X", "Y", "Z"}:  # vectors: Normal, Position (Vector has W)
            axes = "XYZW" if "W" in comps else "XYZ"
            out[pass_name] = np.stack([comps[c] for c in axes], axis=-1)
        elif len(comps) == 1:
            out[pass_name] = next(iter(comps.values()))
        else:
            out[pass_name] = comps
    return out


def render_combined(scene, folder, name="render") -> np.ndarray:
    return render_passes(scene, folder, name)["Combined"]
