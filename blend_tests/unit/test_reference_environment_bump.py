"""The EMBM twin (lucent.reference.environment_bump): with a zero slope or scale it reads the
mirror direction itself; its direction error against the per-pixel reflection grows with the
slope (what the thesis's constant bump matrix cannot follow). No bpy, no GPU
(blend_tests/render/test_twin_environment_bump.py holds the GPU to the twin)."""

import numpy as np

from lucent.reference.environment_bump import embm_angular_error, embm_dudv_uv
from lucent.reference.world_light import direction_to_equirectangular


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_no_slope_reads_the_mirror_direction():
    rng = np.random.default_rng(4)
    R = _unit(rng.normal(size=(500, 3)))
    slope = rng.uniform(-0.4, 0.4, (500, 2))
    np.testing.assert_allclose(embm_dudv_uv(R, 0.0 * slope, 0.3), direction_to_equirectangular(R))
    np.testing.assert_allclose(
        embm_dudv_uv(R, slope, np.zeros(500)), direction_to_equirectangular(R)
    )
    assert np.all(embm_angular_error(R, R, 0.0 * slope, 0.3) < 1e-6)


def test_offset_moves_the_lookup_by_the_scaled_slope():
    R = np.array([[1.0, 0.0, 0.0]])  # u = 0.5, v = 0.5: the equator
    uv = embm_dudv_uv(R, np.array([[0.1, -0.2]]), np.array([0.5]))
    np.testing.assert_allclose(uv, [[0.55, 0.4]])
    # 0.05 of a turn in u and 0.1 of pi in v: 18 degrees each at the equator.
    error = embm_angular_error(R, R, np.array([[0.1, 0.0]]), np.array([0.5]))
    np.testing.assert_allclose(error, [2.0 * np.pi * 0.05], rtol=1e-9)
