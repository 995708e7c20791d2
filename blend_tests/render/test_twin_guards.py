"""shaders/common/guards.glsl on the GPU against its float64 twin (lucent.reference.guards):
the parsed guard values and safe_normalize; and the GPU harness (devkit.gpu_probe) itself.

Tolerance and method of every test_twin_*.py: see devkit/twin_checks.py. The twin's own maths
(parsing guards.glsl, closed forms) is tested in blend_tests/unit/test_reference_guards.py.
"""

import math

import numpy as np
import pytest

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32, unit
from lucent.core.variant import SURFACE_FRAGMENT_LIBRARY
from lucent.reference import guards
from lucent.reference.guards import safe_normalize
from lucent.reference.lights import LIGHT_AREA

LIB = SURFACE_FRAGMENT_LIBRARY


def test_gpu_sees_the_parsed_guard_values():
    out = probe(
        LIB,
        "result = vec4(LUCENT_MIN_DIST_SQ, LUCENT_MIN_LEN_SQ, LUCENT_PI, float(LIGHT_AREA));",
        {"unused": np.zeros(1)},
    )[0]
    expected = [guards.MIN_DIST_SQ, guards.MIN_LEN_SQ, guards.PI, LIGHT_AREA]
    np.testing.assert_array_equal(out, np.array(expected, dtype=np.float32))


# -- safe_normalize -------------------------------------------------------------------------


def _normalize_sweep():
    rng = np.random.default_rng(1)
    dirs = unit(rng.normal(size=(12000, 3)))
    length = np.empty(12000)
    length[:6000] = 10.0 ** rng.uniform(-9.8, 6.0, 6000)  # |v|^2 > guard: unit result
    length[6000:9000] = 10.0 ** rng.uniform(-15.0, -10.2, 3000)  # below: zero
    # Just either side of the guard |v|^2 = LUCENT_MIN_LEN_SQ (1%: far beyond float32 error).
    edge = math.sqrt(guards.MIN_LEN_SQ)
    length[9000:10000] = edge * math.sqrt(1.01)
    length[10000:11000] = edge * math.sqrt(0.99)
    length[11000:] = 1.0
    v = dirs * length[:, None]
    special = [
        (0.0, 0.0, 0.0),
        (-0.0, -0.0, -0.0),
        (1.0, 0.0, 0.0),
        (0.0, -1.0, 0.0),
        (0.0, 0.0, 1e-30),  # squares underflow float32 to 0: zero in both
        (1e-12, -1e-12, 1e-12),
        (1e6, 1e-6, 0.0),
    ]
    return f32(np.concatenate([v, special]))


def test_safe_normalize_gpu_matches_twin():
    v = _normalize_sweep()
    gpu_out = probe(LIB, "result = vec4(safe_normalize(v.xyz), 0.0);", {"v": v})[:, :3]
    twin = safe_normalize(v)
    zero = np.sum(v * v, axis=1) <= guards.MIN_LEN_SQ
    assert 3000 < zero.sum() < 6000
    assert_matches("safe_normalize", gpu_out, twin, groups=np.where(zero, "zero", "unit"))
    np.testing.assert_array_equal(gpu_out[zero], 0.0)
    np.testing.assert_allclose(np.linalg.norm(gpu_out[~zero], axis=1), 1.0, atol=1e-6)


# -- the harness itself ---------------------------------------------------------------------


def test_run_on_gpu_reraises_and_restores_the_scene(scene):
    import bpy

    def fails():
        import gpu

        gpu.state.viewport_get()  # the GPU is usable here
        raise KeyError("from inside the render")

    cameras = len(bpy.data.cameras)
    with pytest.raises(KeyError, match="from inside the render"):
        run_on_gpu(fails)
    assert run_on_gpu(lambda: run_on_gpu(lambda: 42)) == 42  # nested: same context
    assert scene.render.engine == "LUCENT"
    assert (scene.render.resolution_x, scene.render.resolution_y) == (64, 64)
    assert scene.camera is None and len(bpy.data.cameras) == cameras
