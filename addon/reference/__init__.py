"""Float64 NumPy twins of Lucent's GLSL light functions (see shaders/*.glsl).

Each twin mirrors one GLSL function line by line, with the same guards (parsed from
shaders/common/guards.glsl, never retyped here), vectorised over arrays of inputs: leading axes are
points, the last axis the GLSL vector. They are the ground truth the shaders are tested
against (blend_tests/render/test_twin_*.py) and are themselves tested against closed forms.
Pure NumPy: importable without bpy or a GPU context.
"""

from . import diffuse, guards, lights, texture_sampling

__all__ = ["diffuse", "guards", "lights", "texture_sampling"]
