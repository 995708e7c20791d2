"""Float64 twin of shaders/lighting/cel.glsl: a light's diffuse response as flat tones."""

import numpy as np

from .guards import load_defines

MIN_RESPONSE = float(load_defines("lighting/cel.glsl")["LUCENT_CEL_MIN_RESPONSE"])


def cel_tone(share, bands):
    """The tone of the band `share` (0..1) falls in: 0, 1 / (bands - 1), ..., 1."""
    band = np.minimum(np.floor(np.clip(share, 0.0, 1.0) * bands), bands - 1.0)
    return band / (bands - 1.0)


def cel_response(response, head_on, lit, bands):
    """The banded response (..., 3) for responses, head-on responses (..., 3), the light's
    unshadowed share `lit`."""
    response, head_on = np.asarray(response, np.float64), np.asarray(head_on, np.float64)
    peak = np.max(head_on, axis=-1)
    safe = np.where(peak > MIN_RESPONSE, peak, 1.0)
    share = np.asarray(lit, np.float64) * np.max(response, axis=-1) / safe
    tone = np.where(peak > MIN_RESPONSE, cel_tone(share, bands), 0.0)
    return head_on * tone[..., None]
