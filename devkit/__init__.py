"""Scene builders shared by the tests and the scripts (Blender data only; the renderer never
sees these): `builders` (objects, lights, cameras, materials), `render_io` (render and read
EXR passes), `comparison` (the Cycles-agreement scene), `framing` (the camera cases)."""
