"""The data passes' planning rule (core/passes.py): one draw of every surface at pixel centres
into two targets, the world normal with the object's Pass Index and the world position with
the material's, when the view layer asks for Normal, Position, an index or Mist."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec
from .surface_plan import SCENE_DEPTH

DATA_NORMAL = "data_normal"  # xyz the world normal (zero: background), w the object's index
DATA_POSITION = "data_position"  # xyz the world position, w the material's index


@dataclass(frozen=True, kw_only=True)
class DataPassNode(PassNode):
    """The data passes at pixel centres (the camera's own projection, no jitter)."""

    kind = "data_passes"


def plan_data_passes(graph, frame, settings):
    if not settings.data_passes:
        return
    graph.declare(DATA_NORMAL, TargetSpec("RGBA32F"))
    graph.declare(DATA_POSITION, TargetSpec("RGBA32F"))
    graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
    graph.add(DataPassNode(name="data_passes", writes=(DATA_NORMAL, DATA_POSITION, SCENE_DEPTH)))
    graph.data_outputs = (DATA_NORMAL, DATA_POSITION)
