"""Tests run headless in one bpy process with Lucent loaded from the source tree."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import bpy  # noqa: E402

from devkit.load import load_lucent  # noqa: E402

load_lucent()


@pytest.fixture
def scene():
    """An empty scene set up for numeric checks: Lucent, Standard view, 64x64 px."""
    from devkit.builders import empty_scene

    return empty_scene()


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: renders with Cycles or EEVEE")
    bpy.app.debug_value = 0
