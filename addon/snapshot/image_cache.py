"""Images read into NumPy once per content, as the GPU keeps them: 8-bit images as 8-bit
texels (their sRGB transfer decoded per texel in the shader), float images as float32.

Blender keeps no version number on an image, so an image that is not dirty (unchanged since
it was loaded or saved) is identified by its name, file path, size and source and read once;
a dirty one (painted, or filled by a script) is read again and keyed by a checksum of its
pixels, so it is never drawn stale. Warm frames of a model with clean textures read nothing.
"""

import zlib

import numpy as np

from ..core.scene_data import TextureData

_clean = {}  # (name_full, filepath, size, source, colour space) -> TextureData
_MAX_CLEAN = 64  # images kept; the oldest entry goes first
LINEAR_SPACES = ("Linear Rec.709", "Non-Color", "Linear", "Linear CIE-XYZ E")


def _read(image) -> np.ndarray:
    width, height = image.size
    pixels = np.empty(width * height * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    return pixels.reshape(height, width, 4)


def associate_alpha(texels) -> np.ndarray:
    """Cycles' premultiplication of 8-bit texels (BlenderImageLoader load_byte_pixels): each
    colour byte times the alpha byte, divided by 255 in integers (truncated)."""
    out = texels.copy()
    alpha = texels[..., 3:4].astype(np.uint16)
    out[..., :3] = (texels[..., :3].astype(np.uint16) * alpha // 255).astype(np.uint8)
    return out


def extract_image(image, warnings) -> TextureData | None:
    """`image` read (once per content), or None with a warning where it has no pixels."""
    width, height = image.size
    if width == 0 or height == 0 or not image.has_data and not image.pixels:
        warnings.append(f"image {image.name!r} has no pixels (missing file?)")
        return None
    return read_image(image, warnings)


def read_image(image, warnings) -> TextureData:
    space = image.colorspace_settings.name
    srgb = not image.is_float and space == "sRGB"
    if space not in (*LINEAR_SPACES, "sRGB"):
        warnings.append(f"image {image.name!r}: colour space {space!r} read as linear")
    # Cycles associates (premultiplies) the alpha of an 8-bit image unless it is data or its
    # alpha is channel-packed or ignored (image_associate_alpha, blender/image.cpp).
    associate = (
        not image.is_float
        and space != "Non-Color"
        and image.alpha_mode not in ("CHANNEL_PACKED", "NONE")
    )
    identity = (
        image.name_full,
        image.filepath,
        tuple(image.size),
        image.source,
        space,
        associate,
    )
    if not image.is_dirty and identity in _clean:
        return _clean[identity]
    pixels = _read(image)
    checksum = zlib.adler32(pixels.tobytes())
    if image.is_float:
        data = TextureData(key=f"{image.name_full}:{checksum:08x}", pixels=pixels)
    else:
        # A byte image's floats are its bytes / 255: rounding gives the bytes back exactly.
        texels = np.rint(pixels * 255.0).astype(np.uint8)
        if associate:
            texels = associate_alpha(texels)
        data = TextureData(
            key=f"{image.name_full}:{checksum:08x}{':assoc' if associate else ''}",
            texels8=texels,
            srgb=srgb,
            associated=associate,
        )
    if not image.is_dirty:
        if len(_clean) >= _MAX_CLEAN:
            del _clean[next(iter(_clean))]
        _clean[identity] = data
    return data


def read_lut(image):
    """A LUT image's values as stored (8-bit codes / 255, or floats: no colour decoding, the
    LUT holds sRGB-encoded outputs), read once per content; None without a LUT strip."""
    from ..core.post.post_options import LutData, lut_problem

    if image is None or lut_problem(*image.size) is not None:
        return None
    data = read_image(image, [])
    values = data.pixels if data.pixels is not None else data.texels8 / np.float32(255.0)
    return LutData(key=data.key, values=values)
