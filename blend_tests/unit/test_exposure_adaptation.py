"""The auto exposure's adaptation (reference/exposure.py adapted_ev, what the meter applies):
exponential at the speed of its direction, none for final renders (no previous exposure) or
after an edit (infinite time: the target)."""

import math

import pytest

from lucent.core.post.post_options import ExposureOptions
from lucent.reference.exposure import adapted_ev


def test_a_brighter_scene_adapts_at_speed_up_a_darker_at_speed_down():
    up = ExposureOptions(speed_up=3.0, speed_down=1.0, previous_ev=0.0, elapsed=1 / 24)
    assert adapted_ev(-2.0, up) == pytest.approx(-2.0 * (1 - math.exp(-3.0 / 24)))
    assert adapted_ev(2.0, up) == pytest.approx(2.0 * (1 - math.exp(-1.0 / 24)))


def test_without_a_previous_exposure_or_time_it_is_the_target():
    assert adapted_ev(1.5, ExposureOptions()) == 1.5
    options = ExposureOptions(speed_up=0.0, previous_ev=0.0, elapsed=math.inf)
    assert adapted_ev(-1.0, options) == -1.0
    frozen = ExposureOptions(speed_up=0.0, speed_down=0.0, previous_ev=0.5, elapsed=1.0)
    assert adapted_ev(-1.0, frozen) == 0.5  # speed 0: it stays
