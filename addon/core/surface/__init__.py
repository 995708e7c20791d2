"""Surfaces: what is drawn (surface_plan.py, pure), the surface shaders built from a
SurfaceVariant (surface_shader.py), the draws (draws.py) and the passes that draw them: the
Z pass and the AA samples (surface_pass.py) and their accumulation (accumulate_pass.py)."""
