"""The viewport's progressive samples (issue 12, point 6): the first redraw after a change
draws a preview (one AA sample at its cheapest: preview_settings), each later redraw draws
the frame's next sample and adds it to a running sum, until the viewport's sample count is
reached; then a redraw draws nothing and shows the sum's mean.

A redraw after a change so costs one sample's passes instead of all of them, and the
finished mean is the frame F12 draws with the same samples: each redraw draws its sample of
the whole frame's pattern (RenderSettings.sample_base / sample_total: the same sub-pixel
offsets, lens points and hashes), and the post passes (bloom, the grade) run over the mean,
as they do over a motion-blurred frame's steps (Renderer.post_process_texture).

What reads the redraw before (the reconstructed motion blur's extrapolation, the auto
exposure's adaptation, the motion trail), outlines and a gathered depth of field (each reads
one sample's depth) keep drawing every sample on every redraw."""

from dataclasses import replace

import gpu
import numpy as np

from .core.post.post_options import post_enabled, without_post
from .core.surface.accumulate_pass import draw_weighted_sum

SAMPLES_PER_REDRAW = 1


def preview_settings(settings):
    """The first redraw after a change: one sample with its cheapest shadows (one map
    lookup a light, no penumbra search) and one direction a sized light's disc, shown but
    not kept in the sum, so that redraw costs less than a sample of the frame and the
    finished frame is still F12's. Shadow filtering is most of a sample's cost here (a
    960 x 540 frame's four PCSS lights took 4.9 s against 0.33 s unshadowed,
    docs/LIGHTS.md)."""
    return replace(settings, shadow_filter="NONE", light_size_samples=0)


def progressive_allowed(settings, camera, carried: bool) -> bool:
    """Whether this redraw's frame can be drawn sample by sample (see above)."""
    gathered_dof = settings.dof_gather is not None and camera.lens is not None
    return not (
        carried or settings.outline is not None or settings.trail_alpha > 0.0 or gathered_dof
    )


def view_key(camera) -> tuple:
    """What of the view a finished sum was drawn from: the matrices, size and lens."""
    return (
        camera.width,
        camera.height,
        np.asarray(camera.view_matrix, dtype=np.float64).tobytes(),
        np.asarray(camera.projection_matrix, dtype=np.float64).tobytes(),
        repr(camera.lens),
    )


class ProgressiveSamples:
    """The running sum of a view's samples and its mean, as textures kept between redraws
    (two of the frame's size: the memory of a redraw is the same on the thousandth)."""

    def __init__(self, renderer):
        self.renderer = renderer
        self.key = None  # (the session's change count, view_key) the sum was drawn for
        self.done = 0  # samples in the sum
        self.total = 0  # the viewport's sample count the sum goes to
        self.shown = None  # (texture, stats) of the last finished redraw
        self.previewed = False  # the first redraw after the change (preview_settings) drawn
        self._sum = self._mean = None

    @property
    def finished(self) -> bool:
        return self.key is not None and self.done >= self.total

    def restart(self, key, total: int):
        self.key, self.done, self.total, self.shown = key, 0, max(int(total), 1), None
        self.previewed = False

    @property
    def wants_preview(self) -> bool:
        """Whether this redraw is the preview (a frame of more than one sample, first)."""
        return self.total > 1 and self.done == 0 and not self.previewed

    def next_settings(self, settings):
        """The settings of this redraw's part: its samples of the frame's, no post passes."""
        count = min(SAMPLES_PER_REDRAW, self.total - self.done)
        return replace(
            without_post(settings),
            aa_samples=count,
            sample_base=self.done,
            sample_total=self.total,
        )

    def add(self, color_texture, samples: int, *, finished: bool = False):
        """Add a part's mean colour of `samples` samples; `finished`: nothing more to add (a
        frame with nothing to draw is its background at once)."""
        width, height = color_texture.width, color_texture.height
        if self._sum is None or (self._sum.width, self._sum.height) != (width, height):
            self._sum = gpu.types.GPUTexture((width, height), format="RGBA32F")
            self._mean = gpu.types.GPUTexture((width, height), format="RGBA32F")
            self._sum_fb = gpu.types.GPUFrameBuffer(color_slots=(self._sum,))
            self._mean_fb = gpu.types.GPUFrameBuffer(color_slots=(self._mean,))
        summed = self.done + samples
        draw_weighted_sum(
            self.renderer, self._sum_fb, [color_texture], float(samples), add=self.done > 0
        )
        draw_weighted_sum(self.renderer, self._mean_fb, [self._sum], 1.0 / summed, add=False)
        self.done = self.total if finished else summed

    def mean(self, settings, *, sync=False):
        """(the mean's texture after the post passes, their timings, exposure_ev)."""
        return self.with_post(self._mean, settings, sync=sync)

    def with_post(self, texture, settings, *, sync=False):
        """(`texture` after the frame's post passes, their timings, exposure_ev): the mean's,
        or the preview's."""
        if not post_enabled(settings):
            return texture, [], None
        return self.renderer.post_process_texture(texture, settings, sync=sync)

    def free(self):
        self._sum = self._mean = self._sum_fb = self._mean_fb = None
        self.key, self.shown = None, None
