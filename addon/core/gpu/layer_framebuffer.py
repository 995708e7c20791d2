"""A framebuffer that renders into one layer of an array texture, on every Blender version.

Blender 4.2 and 4.5 parse the attachment dict's keys inverted (the value under "texture" is
read as the layer, the one under "layer" as the texture: "'GPUTexture' object cannot be
interpreted as an integer"); 5.0 reads them as documented. Feature detection, not a version
check: the documented form is tried first, then the swapped one, and the one that worked is
kept for the process.
"""

import gpu

_form = None  # "documented" or "swapped", once one has worked


def _attachment(form, texture, layer):
    if form == "documented":
        return {"texture": texture, "layer": layer}
    return {"texture": layer, "layer": texture}


def layer_framebuffer(depth, texture, layer):
    """A GPUFrameBuffer with `depth` and layer `layer` of `texture` as its only colour slot."""
    global _form
    error = None
    for form in [_form] if _form else ["documented", "swapped"]:
        try:
            fb = gpu.types.GPUFrameBuffer(
                depth_slot=depth, color_slots=(_attachment(form, texture, layer),)
            )
        except (TypeError, ValueError) as exc:
            error = exc
            continue
        _form = form
        return fb
    raise error
