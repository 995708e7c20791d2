"""The GLSL generator of material graphs (pure Python): a sub-expression feeding two sockets
is generated once, an image is sampled once whichever outputs are read, a colour in a float
socket is its luminance."""

from lucent.core.material_ir import ColorRamp, Const, ImageSample, Luminance, Mix, MixValue
from lucent.core.surface.material_codegen import color_function, scalar_function

RAMP_TABLE = tuple((i / 3, 0.5, 1 - i / 3, 1.0) for i in range(4))


def test_a_shared_sub_expression_is_generated_once():
    image = ImageSample(slot=0, srgb=True)
    alpha = ImageSample(slot=0, srgb=True, alpha=True)
    expr = Mix("MULTIPLY", alpha, image, image)
    glsl = color_function("material_base_color", expr)
    assert glsl.count("texture_uv_mip_linear(") == 1 and glsl.count("srgb_to_linear(") == 1
    assert glsl.count(".aaa") == 0 and ".a;" in glsl  # the factor reads the same sample


def test_a_ramp_read_twice_keeps_one_table():
    factor = ImageSample(slot=1, srgb=False, alpha=True)
    color = ColorRamp(factor, RAMP_TABLE)
    alpha = ColorRamp(factor, RAMP_TABLE, alpha=True)
    glsl = scalar_function("material_roughness", MixValue(Luminance(color), alpha, Const((0.5,))))
    assert glsl.count("const vec4 ") == 1
    assert "rgb_to_gray(" in glsl
