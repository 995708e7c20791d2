"""The camera of one AA sample, as every per-sample pass draws with it (the surfaces, the
depth under shadow volumes and under planar shadows): the sub-pixel jitter, the point of the
lens it sees through where the camera has depth of field (core/camera_lens.py), and the
sample's index in the frame block, which hashed alpha reads so that all of a sample's passes
drop the same fragments."""

from dataclasses import replace
from functools import lru_cache

import gpu

from ..aa_pattern import jitter_projection
from ..blocks import pack_frame
from ..camera_lens import aperture_offsets, lens_view_projection


@lru_cache(maxsize=16)
def _lens_offsets(lens, count):
    offsets = aperture_offsets(lens, count)
    offsets.flags.writeable = False  # shared by every caller
    return offsets


def sample_camera(camera, sample: int, samples: int):
    """The camera as render sample `sample` of `samples` sees: moved to its point of the lens
    (depth of field), or as it is."""
    if camera.lens is None:
        return camera
    count = max(samples, 1)
    offset = _lens_offsets(camera.lens, count)[sample % count]
    view, projection = lens_view_projection(
        camera.view_matrix, camera.projection_matrix, offset, camera.lens.focus_distance
    )
    return replace(camera, view_matrix=view, projection_matrix=projection)


def frame_sample(ctx, node) -> tuple[int, int]:
    """(this sample's index, the frame's samples) across the whole frame: a frame drawn in
    parts (motion blur's time steps, RenderSettings.sample_base / sample_total) numbers its
    samples on from part to part, so the lens points, hashed alpha and the glossy discs'
    jitter do not repeat."""
    settings = ctx.settings
    total = settings.sample_total or ctx.graph.samples
    return settings.sample_base + (node.sample or 0), max(total, 1)


def sample_frame(ctx, node, projection_transform=None, *, through_lens=True):
    """(view-projection matrix, FrameBlock ubo) of `node`'s AA sample. `projection_transform`:
    applied to the jittered projection first (shadow volumes move the far plane away);
    `through_lens` False: the lens's centre (a pass made once for all the frame's samples)."""
    graph = ctx.graph
    sample, samples = frame_sample(ctx, node)
    camera = sample_camera(ctx.camera, sample, samples) if through_lens else ctx.camera
    projection = jitter_projection(camera.projection_matrix, node.offset, graph.width, graph.height)
    if projection_transform is not None:
        projection = projection_transform(projection)
    view_projection = projection @ camera.view_matrix
    block = pack_frame(camera, view_projection, sample, samples)
    return view_projection, gpu.types.GPUUniformBuf(block)
