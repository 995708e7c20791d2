"""The compositor from tests: a node tree whose output is what gets saved (Blender 5.0: a
compositor node group with a Group Output; 4.x: the scene's tree with a Composite node), and
the composited frame rendered to a 32-bit EXR and read back."""

import bpy
import numpy as np


def compositor_output(scene, name="Composite"):
    """(tree, output node) of a new, empty compositor tree for `scene`."""
    if hasattr(scene, "compositing_node_group"):  # Blender 5.0: a compositor node group
        tree = bpy.data.node_groups.new(name, "CompositorNodeTree")
        scene.compositing_node_group = tree
        tree.interface.new_socket("Image", in_out="OUTPUT", socket_type="NodeSocketColor")
        return tree, tree.nodes.new("NodeGroupOutput")
    scene.use_nodes = True
    tree = scene.node_tree
    tree.nodes.clear()
    return tree, tree.nodes.new("CompositorNodeComposite")


def render_composited(scene, path) -> np.ndarray:
    """The compositor's output for `scene` saved to `path` (32-bit EXR), (h, w, 4), top row
    first."""
    settings = scene.render.image_settings
    if hasattr(settings, "media_type"):
        settings.media_type = "IMAGE"
    settings.file_format, settings.color_depth = "OPEN_EXR", "32"
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(str(path))
    pixels = np.empty(len(image.pixels), np.float32)
    image.pixels.foreach_get(pixels)
    return pixels.reshape(image.size[1], image.size[0], 4)[::-1]
