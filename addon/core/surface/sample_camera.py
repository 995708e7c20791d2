"""The camera of one AA sample, as every per-sample pass draws with it (the surfaces, the
depth under shadow volumes and under planar shadows): the sub-pixel jitter, and the sample's
index in the frame block, which hashed alpha reads so that all of a sample's passes drop the
same fragments."""

import gpu

from ..aa_pattern import jitter_projection
from ..blocks import pack_frame


def sample_frame(ctx, node, projection_transform=None):
    """(view-projection matrix, FrameBlock ubo) of `node`'s AA sample. `projection_transform`:
    applied to the jittered projection first (shadow volumes move the far plane away)."""
    camera, graph = ctx.camera, ctx.graph
    projection = jitter_projection(camera.projection_matrix, node.offset, graph.width, graph.height)
    if projection_transform is not None:
        projection = projection_transform(projection)
    view_projection = projection @ camera.view_matrix
    sample = node.sample or 0
    block = pack_frame(camera, view_projection, sample, max(graph.samples, 1))
    return view_projection, gpu.types.GPUUniformBuf(block)
