"""Post-processing: the passes after the frame's samples (bloom, exposure, grading)."""
