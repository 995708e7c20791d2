"""A rendered frame's images on the CPU, for F12 renders: each time step's put together from
its parts (tiles), and the result written into Blender's render result under this Blender's
pass names (core/passes.py)."""

import time

import bpy
import numpy as np

from .core.aovs import aov_images, written_aovs
from .core.cryptomatte import cryptomatte_images, rank_targets
from .core.passes import RENDER_PASSES, data_pass_images

# The passes' names in this Blender (engine.update_render_passes registers them so).
PASS_NAMES = {p.key: p.blender_name(bpy.app.version) for p in RENDER_PASSES}


class StepImages:
    """One time step's images put together from its parts (tiles): its colour and, for the
    step nearest the frame (`with_passes`), the Depth pass and the data passes' targets."""

    def __init__(self, rect, settings, *, with_passes: bool, with_cryptomatte: bool = False):
        self.rect, self.settings, self.with_passes = rect, settings, with_passes
        # Another time step's Cryptomatte ranks too (a motion-blurred frame merges them).
        self.with_cryptomatte = with_cryptomatte and settings.cryptomatte is not None
        self.color = self.depth = self.vector = None
        self.data = {}  # data-pass target -> image
        self.light_groups = {}  # light group -> its colour (core/light_groups.py)

    def add(self, output, part):
        """A part's images (its drawn margin cut off) into the step's."""

        def paste(images, image):
            return self._paste_part(images, image, part)

        self.color = paste(self.color, output.read_color())
        if self.with_cryptomatte and not self.with_passes:
            options = self.settings.cryptomatte
            ranks = {t for kind in options.kinds for t in rank_targets(kind, options)}
            for name, image in output.read_data(only=ranks).items():
                self.data[name] = paste(self.data.get(name), image)
        if not self.with_passes:
            return
        settings = self.settings
        if settings.use_depth_pass:
            self.depth = paste(self.depth, output.read_depth())
        if settings.data_passes or settings.cryptomatte is not None or settings.aovs:
            for name, image in output.read_data().items():
                self.data[name] = paste(self.data.get(name), image)
        if settings.vector_motion is not None:
            self.vector = paste(self.vector, output.read_vector())

    def add_light_group(self, group, image, part):
        """A part's colour of a light group (its render's, or drawn beside the frame's) into
        the step's."""
        self.light_groups[group] = self._paste_part(self.light_groups.get(group), image, part)

    def _paste_part(self, images, image, part):
        """`image` of a part, its drawn margin cut off, into the step's `images`."""
        rows, columns = part.inner
        return _paste(images, image[rows, columns], part.rect, self.rect)

    def cryptomatte_images(self) -> dict:
        return cryptomatte_images(self.data, self.settings.cryptomatte, self.rect)

    def pass_images(self, camera) -> dict:
        """{pass key: image} of the data passes (core/passes.py)."""
        settings, images = self.settings, {}
        keys = [key for key in settings.data_passes if key != "vector"]
        if keys and self.data:
            camera_to_world = np.linalg.inv(np.asarray(camera.view_matrix, np.float64))
            images = data_pass_images(
                keys, self.data, camera_to_world, camera.is_orthographic, settings.mist
            )
        if settings.cryptomatte is not None:
            images.update(cryptomatte_images(self.data, settings.cryptomatte, self.rect))
        if settings.aovs:
            aovs = written_aovs(settings.aovs, settings.data_passes)
            images.update(aov_images(self.data, aovs, self.rect))
        if self.vector is not None:
            images["vector"] = np.ascontiguousarray(self.vector, np.float32)
        return images


def write_result(engine, view_layer, rect, color, depth, data_images, metadata) -> float:
    """Combined, Depth and the data passes into Blender's result, and `metadata` ({field:
    text}: Cryptomatte's) into its stamp data, which the saved EXR carries; returns the
    milliseconds."""
    start = time.perf_counter()
    # Blender's result is already the border rectangle: its coordinates start at the border.
    result = engine.begin_result(0, 0, rect[2], rect[3], layer=view_layer.name)
    try:
        layer = result.layers[0]
        combined = np.ascontiguousarray(color, np.float32)
        layer.passes["Combined"].rect.foreach_set(combined.ravel())
        if depth is not None:
            layer.passes["Depth"].rect.foreach_set(np.ascontiguousarray(depth).ravel())
        for key, image in data_images.items():  # Cryptomatte's and AOVs' keys are their names
            layer.passes[PASS_NAMES.get(key, key)].rect.foreach_set(image.ravel())
    finally:
        engine.end_result(result)
    if metadata:  # on the render's own result, as Cycles stamps it: a part's is not kept
        frame_result = engine.get_result()
        for field, text in metadata.items():
            frame_result.stamp_data_add_field(field, text)
    return 1000.0 * (time.perf_counter() - start)


def _paste(frame_pixels, part_pixels, part_rect, rect):
    """`part_pixels` (a tile's, rows bottom-up) into the frame's array at `part_rect` (the
    frame's pixels; `rect` the frame's or its border's, where the array starts)."""
    if frame_pixels is None:
        if part_rect == rect:
            return part_pixels
        frame_pixels = np.zeros((rect[3], rect[2], *part_pixels.shape[2:]), part_pixels.dtype)
    x, y, w, h = part_rect
    frame_pixels[y - rect[1] : y - rect[1] + h, x - rect[0] : x - rect[0] + w] = part_pixels
    return frame_pixels
