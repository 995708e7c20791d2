"""The frame graph: typed pass nodes and targets (frame_graph.py, pure), the GPU pass base
class and its registry (gpu_passes.py), the target pool and the executor."""
