"""GPU objects kept between frames: compiled shaders, meshes, textures, and reading textures
back. Everything here needs Blender's gpu module and a GPU context."""
