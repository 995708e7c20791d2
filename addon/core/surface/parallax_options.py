"""How a parallax-mapped relief is drawn (issue 10; shaders/surface/parallax.glsl): the
technique, the search's step counts, its self-shadows and silhouette, from Material → Settings
(material.lucent, read by snapshot/displacement.py). Pure data, hashable: a variant holds it,
and each field that changes the shader is one of its defines. The defaults are the shader's
own (parallax.glsl's #defines, read by the float64 twin, reference/parallax.py)."""

from dataclasses import dataclass, replace

from ...reference.parallax import (
    POM_MAX_STEPS,
    POM_MIN_STEPS,
    POM_SECANT_STEPS,
    SHADOW_STEPS,
)

# POM: the view ray marched (thesis 7.1.5); PARALLAX: one lookup with offset limiting
# (7.1.4); EMBOSS: the height's difference towards each light lights the diffuse (7.1.1).
PARALLAX_MODES = ("POM", "PARALLAX", "EMBOSS")
# NONE: no self-shadows; HARD: a point light's (the edge softened over a share of the
# relief's height); SOFT: the part of the light's disc above the relief's horizon.
SELF_SHADOWS = ("NONE", "HARD", "SOFT")


@dataclass(frozen=True)
class ParallaxOptions:
    mode: str = "POM"
    min_steps: int = POM_MIN_STEPS  # the march's steps head on
    max_steps: int = POM_MAX_STEPS  # ... and at grazing views
    refinement: int = POM_SECANT_STEPS  # secant steps after the march
    self_shadows: str = "SOFT"
    shadow_steps: int = SHADOW_STEPS
    clip_uv: bool = False  # silhouettes: discard where the ray leaves the uv square [0, 1]^2

    def __post_init__(self):
        if self.mode not in PARALLAX_MODES or self.self_shadows not in SELF_SHADOWS:
            raise ValueError(f"parallax mode {self.mode!r} / shadows {self.self_shadows!r}")
        if not 1 <= self.min_steps <= self.max_steps or self.refinement < 0:
            raise ValueError(f"parallax steps {self.min_steps}..{self.max_steps}")

    def defines(self) -> dict:
        """The shader's defines beyond the relief's range (variant.py adds those)."""
        d = {
            "LUCENT_PARALLAX_MIN_STEPS": str(self.min_steps),
            "LUCENT_PARALLAX_MAX_STEPS": str(self.max_steps),
            "LUCENT_PARALLAX_SECANT_STEPS": str(self.refinement),
            "LUCENT_PARALLAX_SHADOW_STEPS": str(self.shadow_steps),
        }
        if self.mode == "PARALLAX":
            d["LUCENT_PARALLAX_OFFSET_LIMITING"] = "1"
        elif self.mode == "EMBOSS":
            d["LUCENT_PARALLAX_EMBOSS"] = "1"
        if self.self_shadows != "NONE" and self.mode != "EMBOSS":
            d[f"LUCENT_PARALLAX_SHADOWS_{self.self_shadows}"] = "1"
        if self.clip_uv and self.mode != "EMBOSS":
            d["LUCENT_PARALLAX_CLIP_UV"] = "1"
        return d


def read_parallax_options(settings, mode: str) -> ParallaxOptions:
    """`settings`: a material's `lucent` property group (None: the defaults). Only what the
    mode reads is taken (what the panel shows for it), so a hidden setting never makes
    another shader."""
    default = ParallaxOptions(mode=mode)
    if settings is None or mode == "EMBOSS":  # emboss reads none of them
        return default
    options = default
    if mode == "POM":  # the search's settings (plain parallax makes one lookup)
        low = int(settings.parallax_min_steps)
        options = replace(
            options,
            min_steps=low,
            max_steps=max(int(settings.parallax_max_steps), low),
            refinement=int(settings.parallax_refinement),
        )
    shadows = settings.parallax_self_shadows
    return replace(
        options,
        self_shadows=shadows,
        shadow_steps=int(settings.parallax_shadow_steps) if shadows != "NONE" else SHADOW_STEPS,
        clip_uv=bool(settings.parallax_clip_uv),
    )
