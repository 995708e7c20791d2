"""The motion-blur steps of a frame (core/motion_blur.py): stratified times inside Blender's
shutter interval for each Position, the render samples shared out, weights from the shutter
curve that sum to one; sub-frame times as RenderEngine.frame_set takes them."""

import pytest

from lucent.core.motion_blur import frame_and_subframe, motion_steps


@pytest.mark.parametrize(
    ("position", "interval"),
    [("START", (0.0, 0.5)), ("CENTER", (-0.25, 0.25)), ("END", (-0.5, 0.0))],
)
def test_the_steps_fill_the_shutters_interval(position, interval):
    steps = motion_steps(64, 0.5, position, 16)
    offsets = [s.offset for s in steps]
    assert len(steps) == 16 and sum(s.samples for s in steps) == 64
    assert interval[0] < min(offsets) and max(offsets) < interval[1]
    assert abs(sum(offsets) / 16 - sum(interval) / 2) < 1e-12  # centred: stratified
    assert abs(sum(s.weight for s in steps) - 1.0) < 1e-12
    assert all(abs(s.weight - 1 / 16) < 1e-12 for s in steps)


def test_samples_are_shared_out_and_the_curve_weighs_the_steps():
    steps = motion_steps(10, 1.0, "CENTER", 4)
    assert [s.samples for s in steps] == [3, 3, 2, 2]
    assert [round(s.weight, 12) for s in steps] == [0.3, 0.3, 0.2, 0.2]
    few = motion_steps(3, 1.0, "START", 16)  # fewer samples than steps: a step a sample
    assert len(few) == 3 and all(s.samples == 1 for s in few)
    ramp = motion_steps(4, 1.0, "START", 4, curve=lambda x: x)  # opening linearly
    weights = [s.weight for s in ramp]
    assert weights == sorted(weights) and abs(sum(weights) - 1.0) < 1e-12
    assert abs(weights[3] / weights[0] - 7.0) < 1e-9  # 0.875 / 0.125
    closed = motion_steps(4, 1.0, "START", 4, curve=lambda x: 0.0)
    assert [s.weight for s in closed] == [0.25] * 4  # a closed curve reads as a box


def test_sub_frames_are_what_frame_set_takes():
    assert frame_and_subframe(5, 0.25) == (5, 0.25)
    assert frame_and_subframe(5, -0.25) == (4, 0.75)
    assert frame_and_subframe(5, 0.0) == (5, 0.0)
