"""Blender's evaluated depsgraph turned into a plain SceneSnapshot (the only reader of bpy data
for the renderer). One builder per final render; the viewport keeps its builder so unchanged
meshes are not extracted again."""

from .builder import SnapshotBuilder

__all__ = ["SnapshotBuilder"]
