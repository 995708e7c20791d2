"""The data passes' planning rule (core/passes.py): one draw of every surface at pixel centres
into two targets, the world normal with the object's Pass Index and the world position with
the material's, when the view layer asks for Normal, Position, an index or Mist; and the
Vector pass's draw (vector_pass.py) when it asks for Vector."""

from dataclasses import dataclass

from ..graph.frame_graph import PassNode, TargetSpec
from ..world.occlusion_plan import OCCLUSION_DEPTH, WORLD_OCCLUSION, WorldOcclusionNode
from .surface_plan import SCENE_DEPTH

DATA_NORMAL = "data_normal"  # xyz the world normal (zero: background), w the object's index
DATA_POSITION = "data_position"  # xyz the world position, w the material's index
DATA_VECTOR = "data_vector"  # Blender's Vector pass
DATA_ENVIRONMENT = "data_environment"  # the world where nothing is in front of it


@dataclass(frozen=True, kw_only=True)
class DataPassNode(PassNode):
    """The data passes at pixel centres (the camera's own projection, no jitter)."""

    kind = "data_passes"


@dataclass(frozen=True, kw_only=True)
class VectorPassNode(PassNode):
    """Blender's Vector pass at pixel centres, from the scene a frame before and after."""

    kind = "vector_pass"
    velocity: object  # post_options.MotionVelocity: the frame before as open, after as close


def plan_data_passes(graph, frame, settings):
    drawn = [k for k in settings.data_passes if k != "vector"]
    if drawn:
        graph.declare(DATA_NORMAL, TargetSpec("RGBA32F"))
        graph.declare(DATA_POSITION, TargetSpec("RGBA32F"))
        graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
        outputs = (DATA_NORMAL, DATA_POSITION)
        if "environment" in drawn:
            graph.declare(DATA_ENVIRONMENT, TargetSpec("RGBA32F"))
            outputs += (DATA_ENVIRONMENT,)
        graph.add(DataPassNode(name="data_passes", writes=(*outputs, SCENE_DEPTH)))
        graph.data_outputs = outputs
    if "ambient_occlusion" in drawn:
        _plan_occlusion_pass(graph, frame)
    if settings.vector_motion is not None:
        graph.declare(DATA_VECTOR, TargetSpec("RGBA32F"))
        graph.declare(SCENE_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
        graph.add(
            VectorPassNode(
                name="vector_pass",
                writes=(DATA_VECTOR, SCENE_DEPTH),
                velocity=settings.vector_motion,
            )
        )
        graph.vector_output = DATA_VECTOR


def _plan_occlusion_pass(graph, frame):
    """The Ambient Occlusion pass reads the world occlusion's visibility: the world light's
    own where the frame occludes it (planned with the first sample), else a GTAO pass for the
    pass alone (the world light stays unoccluded)."""
    if frame.world_occlusion < 0 and frame.draws:
        graph.declare(OCCLUSION_DEPTH, TargetSpec("DEPTH_COMPONENT32F"))
        graph.declare(WORLD_OCCLUSION, TargetSpec("R32F"))
        writes = (OCCLUSION_DEPTH, WORLD_OCCLUSION)
        graph.add(WorldOcclusionNode(name="occlusion_pass", writes=writes))
    if frame.draws:
        graph.data_outputs += (WORLD_OCCLUSION,)
