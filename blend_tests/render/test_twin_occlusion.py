"""shaders/lighting/occlusion.glsl on the GPU against its float64 twin
(lucent.reference.occlusion): GTAO's slice visibility over horizons and normal angles of the
whole hemisphere, the sky maps' direction weight over normals, directions and shares, and the
specular occlusion over view cosines, visibilities and roughnesses.

Tolerance: devkit/twin_checks.py. The twin against the integral it closes:
blend_tests/unit/test_reference_occlusion.py.
"""

import numpy as np

from devkit.gpu_probe import probe
from devkit.twin_checks import assert_matches, f32
from lucent.reference import occlusion as twin

LIB = ("guards.glsl", "occlusion.glsl")


def test_occlusion_gpu_matches_twin():
    rng = np.random.default_rng(31)
    count = 12000
    n = rng.uniform(-np.pi / 2, np.pi / 2, count)
    h1 = np.minimum(n - rng.uniform(0.0, np.pi / 2, count), 0.0)
    h2 = np.maximum(n + rng.uniform(0.0, np.pi / 2, count), 0.0)
    h1[:500], h2[:500] = n[:500] - np.pi / 2, n[:500] + np.pi / 2  # open slices
    h1[500:1000] = h2[500:1000] = 0.0  # closed
    NoV, ao, rough = rng.uniform(0, 1, count), rng.uniform(0, 1, count), rng.uniform(0, 1, count)
    ao[:300], ao[300:600] = 0.0, 1.0
    inputs = {
        k: f32(v)
        for k, v in {"h": np.stack([h1, h2, n], 1), "s": np.stack([NoV, ao, rough], 1)}.items()
    }
    out = probe(
        LIB,
        "result = vec4(gtao_slice_visibility(h.x, h.y, h.z), specular_occlusion(s.x, s.y, s.z),"
        " 0.0, 0.0);",
        inputs,
    )
    h, s = inputs["h"], inputs["s"]
    assert_matches("gtao_slice_visibility", out[:, 0], twin.gtao_slice_visibility(*h.T))
    assert_matches("specular_occlusion", out[:, 1], twin.specular_occlusion(*s.T))


def test_sky_direction_weight_gpu_matches_twin():
    rng = np.random.default_rng(32)
    count = 8000
    N = rng.normal(size=(count, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    d = rng.normal(size=(count, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    d[:400] = -N[:400]  # below the surface: no weight
    share = rng.uniform(0.0, 0.1, count)
    inputs = {"n": f32(N), "d": f32(np.concatenate([d, share[:, None]], axis=1))}
    out = probe(
        LIB, "result = vec4(sky_direction_weight(n.xyz, d.xyz, d.w), 0.0, 0.0, 0.0);", inputs
    )
    n, dw = inputs["n"], inputs["d"]
    expected = twin.sky_direction_weight(n, dw[:, :3], dw[:, 3])
    assert_matches("sky_direction_weight", out[:, 0], expected)
    assert np.all(out[:400, 0] == 0.0)
