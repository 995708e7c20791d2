"""Material > Settings of a parallax-mapped relief (core/surface/parallax_options.py): the
defaults are the shader's own #defines, each technique its defines, bad counts refused."""

import pytest

from lucent.core.surface.parallax_options import ParallaxOptions
from lucent.reference import parallax


def test_the_defaults_are_the_shaders():
    d = ParallaxOptions().defines()
    assert int(d["LUCENT_PARALLAX_MIN_STEPS"]) == parallax.POM_MIN_STEPS == 8
    assert int(d["LUCENT_PARALLAX_MAX_STEPS"]) == parallax.POM_MAX_STEPS == 32
    assert int(d["LUCENT_PARALLAX_SECANT_STEPS"]) == parallax.POM_SECANT_STEPS
    assert int(d["LUCENT_PARALLAX_SHADOW_STEPS"]) == parallax.SHADOW_STEPS
    assert "LUCENT_PARALLAX_SHADOWS_SOFT" in d and "LUCENT_PARALLAX_CLIP_UV" not in d


def test_each_technique_has_its_defines():
    assert "LUCENT_PARALLAX_OFFSET_LIMITING" in ParallaxOptions(mode="PARALLAX").defines()
    emboss = ParallaxOptions(mode="EMBOSS", clip_uv=True).defines()
    assert "LUCENT_PARALLAX_EMBOSS" in emboss  # the surface stays: no shadows, no clipping
    assert not any(k.startswith("LUCENT_PARALLAX_SHADOWS") for k in emboss)
    assert "LUCENT_PARALLAX_CLIP_UV" not in emboss
    hard = ParallaxOptions(self_shadows="HARD", clip_uv=True).defines()
    assert "LUCENT_PARALLAX_SHADOWS_HARD" in hard and "LUCENT_PARALLAX_CLIP_UV" in hard
    none = ParallaxOptions(self_shadows="NONE").defines()
    assert not any(k.startswith("LUCENT_PARALLAX_SHADOWS") for k in none)


@pytest.mark.parametrize(
    "bad", [{"mode": "RELIEF"}, {"min_steps": 0}, {"min_steps": 9, "max_steps": 8}]
)
def test_bad_settings_are_refused(bad):
    with pytest.raises(ValueError):
        ParallaxOptions(**bad)


def test_only_what_the_mapping_reads_is_taken():
    """A setting the panel hides for the mapping never changes its shader."""
    from types import SimpleNamespace

    from lucent.core.surface.parallax_options import read_parallax_options

    settings = SimpleNamespace(
        parallax_min_steps=3,
        parallax_max_steps=5,
        parallax_refinement=0,
        parallax_self_shadows="NONE",
        parallax_shadow_steps=7,
        parallax_clip_uv=True,
    )
    pom = read_parallax_options(settings, "POM")
    assert (pom.min_steps, pom.max_steps, pom.refinement, pom.clip_uv) == (3, 5, 0, True)
    assert pom.shadow_steps == ParallaxOptions().shadow_steps  # no shadows: their steps unread
    parallax = read_parallax_options(settings, "PARALLAX")
    assert parallax == ParallaxOptions(mode="PARALLAX", self_shadows="NONE", clip_uv=True)
    assert read_parallax_options(settings, "EMBOSS") == ParallaxOptions(mode="EMBOSS")
