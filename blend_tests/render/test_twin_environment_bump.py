"""shaders/lighting/environment_bump.glsl on the GPU against its float64 twin
(lucent.reference.environment_bump): EMBM's dU/dV lookup coordinates over mirror directions of
the whole sphere (away from the poles and the seam, where u is ill-defined or wraps), slopes and
scales. Tolerance: devkit/twin_checks.py."""

import numpy as np

from devkit.gpu_probe import probe
from devkit.twin_checks import assert_matches, f32, unit
from lucent.core.variant import SURFACE_FRAGMENT_LIBRARY
from lucent.reference.environment_bump import embm_dudv_uv

LIB = (*SURFACE_FRAGMENT_LIBRARY, "environment_bump.glsl")


def test_embm_dudv_uv_gpu_matches_twin():
    rng = np.random.default_rng(41)
    n = 12000
    R = unit(rng.normal(size=(n, 3)))
    R = R[(np.abs(R[:, 2]) < 0.999) & ~((R[:, 0] < 0) & (np.abs(R[:, 1]) < 1e-3))]
    count = len(R)
    slope = rng.uniform(-0.5, 0.5, (count, 2))
    scale = rng.uniform(0.0, 1.0, count)
    inputs = {
        k: f32(v) for k, v in {"R": R, "s": np.concatenate([slope, scale[:, None]], 1)}.items()
    }
    out = probe(LIB, "result = vec4(embm_dudv_uv(R.xyz, s.xy, s.z), 0.0, 0.0);", inputs)[:, :2]
    s = inputs["s"]
    assert_matches("embm_dudv_uv", out, embm_dudv_uv(inputs["R"], s[:, :2], s[:, 2]))
