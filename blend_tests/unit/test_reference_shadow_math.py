"""The shadow maths twin (lucent.reference.shadow_math) at its limits. No bpy, no GPU
(blend_tests/render/test_twin_shadow_math.py compares it with the GPU)."""

import numpy as np

from lucent.reference import shadow_math as twin


def test_twin_limits():
    """Facing the light: no normal offset and only the constant bias; grazing: tan capped."""
    n = np.array([[0.0, 0.0, 1.0]])
    p = np.array([[1.0, 2.0, 3.0]])
    np.testing.assert_allclose(twin.shadow_offset_point(p, n, n, 0.1, 1.5), p)
    np.testing.assert_allclose(twin.shadow_depth_bias(n, n, 0.1, 1.0, 1.0), 0.1)
    grazing = np.array([[1.0, 0.0, 0.0]])
    np.testing.assert_allclose(
        twin.shadow_depth_bias(n, grazing, 0.1, 1.0, 1.0), 0.1 * (1.0 + twin.MAX_TAN)
    )
    assert twin.cube_face(np.array([[0.0, -2.0, 1.0]]))[0] == 3
    assert twin.pcss_penumbra(2.0, 1.0, 0.5, True) == 0.5
    assert twin.pcss_penumbra(1.0, 2.0, 0.5, True) == 0.0  # blocker behind: no penumbra
