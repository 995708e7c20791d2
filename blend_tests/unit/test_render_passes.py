"""The render passes' table and Mist (lucent/core/passes.py), without Blender."""

from types import SimpleNamespace

import numpy as np

from lucent.core.passes import RENDER_PASSES, MistOptions, mist_values, requested_passes


def test_passes_are_named_as_each_blender_names_them():
    names = {p.key: (p.blender_name((4, 2, 0)), p.blender_name((5, 0, 1))) for p in RENDER_PASSES}
    assert names["object_index"] == ("IndexOB", "Object Index")
    assert names["material_index"] == ("IndexMA", "Material Index")
    assert names["normal"] == ("Normal", "Normal") and names["depth"] == ("Depth", "Depth")


def test_requested_passes_follow_the_view_layer_flags():
    layer = SimpleNamespace(use_pass_z=True, use_pass_mist=False, use_pass_object_index=True)
    assert requested_passes(layer) == ("depth", "object_index")


def test_mist_is_cycles_distance_ramp_with_its_falloff():
    """Points 3 + d m from a camera at the origin looking down -z, start 3, depth 12: the
    ramp d / 12 clamped, squared (quadratic), square-rooted (inverse quadratic); along the
    view axis only for an orthographic camera; 1 where nothing is hit."""
    camera_to_world = np.eye(4)
    offsets = np.array([-1.0, 0.0, 6.0, 12.0, 20.0])
    position = np.zeros((1, 5, 3))
    position[0, :, 0] = 4.0  # off the axis: perspective distance is the length
    position[0, :, 2] = -np.sqrt(np.maximum((3.0 + offsets) ** 2 - 16.0, 0.0))
    hit = np.array([[True, True, True, True, False]])
    distance = np.linalg.norm(position[0], axis=-1)
    ramp = np.clip((distance - 3.0) / 12.0, 0.0, 1.0)
    for exponent, expected in ((1.0, ramp), (2.0, ramp**2), (0.5, np.sqrt(ramp))):
        got = mist_values(position, hit, camera_to_world, False, MistOptions(3.0, 12.0, exponent))
        np.testing.assert_allclose(got[0, :4], expected[:4], atol=1e-6)
        assert got[0, 4] == 1.0
    ortho = mist_values(position, hit, camera_to_world, True, MistOptions(3.0, 12.0, 1.0))
    along = np.clip((np.abs(position[0, :, 2]) - 3.0) / 12.0, 0.0, 1.0)
    np.testing.assert_allclose(ortho[0, :4], along[:4], atol=1e-6)
    flat = mist_values(position, hit, camera_to_world, False, MistOptions(3.0, 0.0, 1.0))
    assert np.isfinite(flat).all() and (flat[0, :4] == 0.0).all()  # no depth: no ramp
