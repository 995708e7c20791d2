"""shaders/surface/nodes.glsl on the GPU against its float64 twin (addon/reference/nodes.py):
every Mix blend mode, Invert and Gamma on 10^4 random colours and factors."""

import numpy as np

from devkit.gpu_probe import probe, run_on_gpu
from devkit.twin_checks import assert_matches, f32
from lucent.core.material_ir import BLENDS, MATH_OPS
from lucent.reference.nodes import node_gamma, node_invert, node_math, node_mix_blend

LIB = ("nodes.glsl",)


def test_colour_nodes_match_their_twin():
    rng = np.random.default_rng(31)
    n = 10000
    x = {
        "a": f32(rng.random((n, 3)) * 1.5),
        "b": f32(rng.random((n, 3)) * 1.5),
        "t": f32(rng.random(n)),
    }
    bodies = {
        blend: f"result = vec4(node_mix_blend({k}, t.x, a.rgb, b.rgb), 0.0);"
        for k, blend in enumerate(BLENDS)
    }
    bodies["invert"] = "result = vec4(node_invert(t.x, a.rgb), 0.0);"
    for k, op in enumerate(MATH_OPS):
        bodies[f"math {op}"] = f"result = vec4(node_math({k}, a.r * 4.0 - 2.0, b.r * 4.0 - 2.0));"
    bodies["gamma"] = "result = vec4(node_gamma(a.rgb - 0.2, 0.5 + 2.0 * t.x), 0.0);"
    out = run_on_gpu(lambda: {k: probe(LIB, body, x) for k, body in bodies.items()})
    t = x["t"].astype(np.float64)
    for blend in BLENDS:
        assert_matches(f"mix {blend}", out[blend][:, :3], node_mix_blend(blend, t, x["a"], x["b"]))
    assert_matches("invert", out["invert"][:, :3], node_invert(t, x["a"]))
    a4 = x["a"][:, 0].astype(np.float64) * np.float32(4.0) - np.float32(2.0)
    b4 = x["b"][:, 0].astype(np.float64) * np.float32(4.0) - np.float32(2.0)
    for op in MATH_OPS:
        assert_matches(f"math {op}", out[f"math {op}"][:, 0], node_math(op, a4, b4))
    gamma = node_gamma(x["a"].astype(np.float64) - np.float32(0.2), 0.5 + 2.0 * t)
    assert_matches("gamma", out["gamma"][:, :3], gamma)
