"""Shadows (thesis 7.2): shadow maps (map_plan.py, map_pass.py), shadow volumes
(volume_geometry.py, volume_plan.py, volume_pass.py) and planar projected shadows
(planar_plan.py, planar_pass.py). `*_plan` modules are pure NumPy and never import a pass."""
