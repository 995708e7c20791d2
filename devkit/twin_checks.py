"""Helpers shared by the GPU-vs-twin tests (blend_tests/render/test_twin_*.py) and the twins'
own tests (blend_tests/unit/test_reference_*.py). Pure NumPy: no bpy at import.

The GPU tests compile the renderer's own GLSL libraries with devkit.gpu_probe and evaluate each
function on >= 10^4 points, edge cases included. The twin is evaluated on the float32-rounded
inputs the GPU receives (`f32`), so only the GPU's own arithmetic separates the two.

Tolerance: max |GPU - twin| <= 1e-4 * (peak |twin| of the sweep group). The GPU works in
float32 (unit roundoff 6e-8) and a function here chains a few dozen operations, so float32
alone gives ~1e-6 of the peak; 1e-4 leaves that a 100x margin while any modelling error (a
wrong constant or guard, a missing factor, a swapped branch, a wrong frame convention) shows
up at >= 1e-3. Relative to the peak, not per point, because float32 cancellation makes
per-point relative errors large where a value crosses 0 (cone edges, grazing angles). Sweeps
are grouped (by light kind, distance decade, radius, ...) so that a group's peak is within
~100x of its values: the 1e8 W/m^2 at a light's centre never loosens the check at 10 m.
"""

import numpy as np

from devkit.sweeps import rotations, unit

__all__ = [
    "MEASURED",
    "SPOT_BLENDS",
    "SPOT_SIZES_DEG",
    "TOL",
    "assert_matches",
    "cone_direction",
    "f32",
    "rotations",
    "smoothstep01",
    "unit",
]

TOL = 1e-4  # of the group's peak; see the module docstring
MEASURED = {}  # label -> worst max|GPU - twin| / peak over its groups (printed with -s)

# Spot cones swept by the lights tests (GPU and twin alike).
SPOT_SIZES_DEG = (30.0, 45.0, 60.0, 90.0, 120.0, 150.0, 180.0)
SPOT_BLENDS = (0.0, 0.25, 0.5, 1.0)


def f32(a) -> np.ndarray:
    """The values the GPU receives, back in float64."""
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def assert_matches(label, gpu_out, twin, groups=None, either=None):
    """max |GPU - twin| <= TOL * peak per group; all finite.

    either: optional (mask, alternative) for points on a hard discontinuity (a spot edge with
    blend 0) where float32 may land on either side: there the GPU may match `alternative`.
    """
    gpu_out = np.asarray(gpu_out, dtype=np.float64)
    twin = np.asarray(twin, dtype=np.float64)
    assert gpu_out.shape == twin.shape
    assert np.isfinite(twin).all(), f"{label}: the twin is not finite"
    assert np.isfinite(gpu_out).all(), f"{label}: the GPU is not finite"
    err = np.abs(gpu_out - twin).reshape(len(twin), -1).max(axis=1)
    if either is not None:
        mask, alternative = either
        alt_err = np.abs(gpu_out - alternative).reshape(len(twin), -1).max(axis=1)
        err = np.where(mask, np.minimum(err, alt_err), err)
    groups = np.zeros(len(twin), dtype=int) if groups is None else np.asarray(groups)
    worst = 0.0
    for g in np.unique(groups):
        m = groups == g
        peak = np.abs(twin[m]).max()
        e = err[m].max()
        assert (
            e <= TOL * peak + 1e-37
        ), f"{label} [{g}]: max |GPU - twin| = {e:.3g} > {TOL:g} * peak {peak:.3g}"
        if peak > 0:
            worst = max(worst, e / peak)
    MEASURED[label] = worst
    print(f"\n{label}: {len(twin)} points, worst max|GPU - twin| / peak = {worst:.3g}")
    return worst


def cone_direction(theta, phi):
    """Unit vector at angle theta from -Z (a light's axis in its local frame)."""
    return np.stack(
        [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), -np.cos(theta)], axis=-1
    )


def smoothstep01(x):
    """Cycles' smoothstep(0, 1, x) (util/math_base.h): clamped Hermite."""
    t = np.clip(x, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)
