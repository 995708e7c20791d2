"""Cel bands (shaders/lighting/cel.glsl) on the GPU against their float64 twin
(reference/cel.py) over shares across every band edge, coloured responses and black head-on
responses; then in a render: a Lambert sphere under a sun, orthographic, its pixels' tones
against the twin's tone of the sphere's analytic N.L (away from the band edges, where the
mesh's interpolated normal decides)."""

import math

import numpy as np
import pytest

from devkit.builders import add_camera, add_light, add_sphere, diffuse_material
from devkit.gpu_probe import probe, run_on_gpu
from devkit.render_io import render_passes
from devkit.twin_checks import assert_matches, f32
from lucent.reference import cel as twin


@pytest.mark.parametrize("bands", [2, 3, 5])
def test_cel_response_matches_twin(bands):
    rng = np.random.default_rng(bands)
    n = 12000
    response = rng.uniform(0.0, 1.0, (n, 3))
    head_on = response + rng.uniform(0.0, 1.0, (n, 3))
    lit = rng.uniform(0.0, 1.0, n)
    edges = np.repeat(np.arange(bands + 1) / bands, 20)[: n // 4]
    lit[: edges.size] = 1.0
    response[: edges.size] = head_on[: edges.size] * edges[:, None]  # shares on the edges
    head_on[-50:] = 0.0  # a model that sends no light head-on
    x = {
        "r": f32(response),
        "h": f32(head_on),
        "l": f32(lit),
    }
    out = run_on_gpu(
        lambda: probe(
            ("guards.glsl", "cel.glsl"),
            "result = vec4(cel_response(r.xyz, h.xyz, l.x), 0.0);",
            x,
            defines={"LUCENT_CEL_BANDS": str(bands)},
        )
    )
    expected = twin.cel_response(
        x["r"].astype(np.float64), x["h"].astype(np.float64), x["l"].astype(np.float64), bands
    )
    # A share computed on a band edge may land either side in float32: only those may differ.
    scaled = (x["l"] * x["r"].max(1) / np.maximum(x["h"].max(1), 1e-20)) * bands
    on_edge = np.abs(scaled - np.round(scaled)) < 1e-5
    assert_matches(f"cel {bands}", out[~on_edge, :3], expected[~on_edge])
    assert np.isfinite(out).all()


def test_cel_bands_in_a_render(scene, tmp_path):
    """Three bands: the sphere's pixels take the tones 0, 1/2, 1 of the head-on light, each
    where the analytic N.L puts it (all pixels 0.02 or more from a band edge)."""
    scene.render.resolution_x = scene.render.resolution_y = 96
    material = diffuse_material("Toon", (0.8, 0.8, 0.8))
    material.lucent.cel_bands = 3
    add_sphere(radius=1.0, segments=96, rings=48, material=material, smooth=True)
    sun = (math.radians(60.0), 0.0, math.radians(30.0))
    add_light("SUN", energy=2.0, rotation=sun, angle=0.0)
    add_camera(location=(0, 0, 10), ortho_scale=2.4)
    scene.lucent.aa_samples = 1
    image = render_passes(scene, tmp_path, "cel")["Combined"][::-1, :, 0].astype(np.float64)
    # The sphere's normal at each pixel centre (the camera looks down -z, 2.4 m across).
    h, w = image.shape
    x = ((np.arange(w) + 0.5) / w - 0.5) * 2.4
    y = ((np.arange(h) + 0.5) / h - 0.5) * 2.4
    X, Y = np.meshgrid(x, y)
    inside = X**2 + Y**2 < 0.95**2
    N = np.stack([X, Y, np.sqrt(np.clip(1 - X**2 - Y**2, 0, 1))], -1)
    from mathutils import Euler, Vector

    L = np.array(Euler(sun, "XYZ").to_matrix() @ Vector((0, 0, 1)))
    cos = np.clip(N @ L, 0.0, 1.0)
    away = np.abs(cos * 3 - np.round(cos * 3)) > 0.06  # 0.02 of the cosine from an edge
    tone = twin.cel_tone(cos, 3)
    peak = image[inside].max()
    measured = image / peak
    check = inside & away
    print(f"{check.sum()} pixels; worst {np.abs(measured - tone)[check].max():.2e}")
    assert check.sum() > 3000
    np.testing.assert_allclose(measured[check], tone[check], atol=1e-4)
    assert set(np.round(measured[inside], 3)) <= {0.0, 0.5, 1.0}
