"""SurfaceVariant: a material's variant holds only the code it uses, and every per-slot piece
of GLSL (masks, half vectors, accumulate samplers) is generated from limits.py."""

import re

import pytest

from lucent.core import limits
from lucent.core import variant as variant_module
from lucent.core.material_ir import Const, ImageSample, MathOp, Mix, TexCoord
from lucent.core.scene_data import MaterialData
from lucent.core.variant import CAMERA_DEPTH, SurfaceVariant, accumulate_glsl


def test_lambert_holds_no_specular_code():
    v = SurfaceVariant.for_material(MaterialData("a"))
    assert v.defines() == {"LUCENT_SHADING_PER_PIXEL": "1"}
    assert "lighting/specular.glsl" not in v.library()
    assert "diffuse_lambert(dot(N, L))" in v.generated_glsl()
    assert "return 0.0;" in v.generated_glsl()  # material_specular
    assert [s[2] for s in v.samplers()] == []


def test_options_select_the_models_glsl():
    ward = SurfaceVariant.for_material(
        MaterialData("b", specular_model="WARD_ANISO", ward_exact=False, shading_method="HYBRID")
    )
    assert ward.options == frozenset() and "specular_ward_aniso_fast(" in ward.generated_glsl()
    assert "anisotropy_frame(" in ward.generated_glsl()
    assert "lighting/specular.glsl" in ward.library()
    exact = SurfaceVariant.for_material(MaterialData("c", specular_model="WARD_ANISO"))
    assert "specular_ward_aniso(" in exact.generated_glsl()
    phong = SurfaceVariant.for_material(
        MaterialData("d", specular_model="PHONG", energy_normalized=True, ward_exact=False)
    )
    assert phong.options == {"energy_normalized"}  # ward_exact is not Phong's option


def test_half_vector_per_vertex_only_where_h_is_per_pixel():
    per_pixel = MaterialData("e", specular_model="BLINN_PHONG", per_vertex_half_vector=True)
    assert SurfaceVariant.for_material(per_pixel).vertex_half_vectors
    gouraud = MaterialData(
        "f", specular_model="BLINN_PHONG", per_vertex_half_vector=True, shading_method="GOURAUD"
    )
    assert not SurfaceVariant.for_material(gouraud).vertex_half_vectors


def test_equal_materials_share_a_variant():
    a = SurfaceVariant.for_material(MaterialData("a", base_color=(1, 0, 0, 1)))
    b = SurfaceVariant.for_material(MaterialData("b", base_color=(0, 1, 0, 1)))
    assert a == b and hash(a) == hash(b)


@pytest.mark.parametrize("half_max", [1, 4, 6])
def test_half_vector_slots_follow_the_limit(monkeypatch, half_max):
    monkeypatch.setattr(variant_module, "VERTEX_HALF_MAX", half_max)
    v = SurfaceVariant(specular="BLINN_PHONG", options=frozenset({"per_vertex_half_vector"}))
    varyings = [name for _i, _t, name in v.varyings() if name.startswith("v_half_")]
    assert varyings == [f"v_half_{k}" for k in range(half_max)]
    fragment = v.generated_glsl()
    assert len(re.findall(r"return v_half_\d+;", fragment)) == half_max
    assert len(re.findall(r"v_half_\d+ = ", v.generated_after_glsl())) == half_max


@pytest.mark.parametrize("lights", [(), (3,), (0, 2, 5, 1)])
def test_mask_slots_follow_the_mask_lights(lights):
    v = SurfaceVariant().with_shadows(None, 0, lights)
    masks = [(unit, name) for unit, _t, name in v.samplers() if name.startswith("shadow_mask")]
    first = limits.SURFACE_SAMPLER_FIRST_MASK
    assert masks == [(first + k, f"shadow_mask_{k}") for k in range(len(lights))]
    code = v.generated_glsl()
    for slot, light in enumerate(lights):
        assert f"(i == {light}) ? ((texelFetch(shadow_mask_{slot}," in code
    assert code.count("texelFetch(shadow_mask_") == len(lights)


def test_too_many_masks_or_lights_is_refused():
    with pytest.raises(ValueError, match="mask lights"):
        SurfaceVariant(mask_lights=tuple(range(limits.MASK_LIGHTS_MAX + 1)))
    assert SurfaceVariant().with_lights(range(limits.STATIC_LIGHTS_MAX + 1)).light_kinds is None
    assert SurfaceVariant().with_lights(()).light_kinds is None
    assert SurfaceVariant().with_lights((0, 1)).light_kinds == (0, 1)


def test_every_variant_fits_the_sampler_units():
    images = [ImageSample(k, False) for k in range(limits.MATERIAL_TEXTURES_MAX)]
    graph = images[0]
    for image in images[1:]:
        graph = Mix("MULTIPLY", Const((0.5,)), graph, image)
    fullest = SurfaceVariant(base_color_graph=graph, normal_map=True).with_shadows(
        "PCSS", 0, range(limits.MASK_LIGHTS_MAX)
    )
    assert fullest.texture_count == limits.MATERIAL_TEXTURES_MAX
    units = [unit for unit, _t, _n in fullest.samplers()]
    assert len(set(units)) == len(units) and max(units) < limits.MIN_FRAGMENT_SAMPLERS
    assert limits.ACCUMULATE_BATCH <= limits.MIN_FRAGMENT_SAMPLERS


@pytest.mark.parametrize("count", [1, 3, 8])
def test_accumulate_sums_one_sampler_per_sample(count):
    code = accumulate_glsl(count)
    assert re.findall(r"texelFetch\((sample_\d+)", code) == [f"sample_{k}" for k in range(count)]


def test_depth_variants():
    assert CAMERA_DEPTH.fragment_outputs() == [("FLOAT", "out_depth")]
    assert CAMERA_DEPTH.library() == ["common/guards.glsl"] and CAMERA_DEPTH.generated_glsl() == ""
    assert ("smooth", "FLOAT", "v_depth") in CAMERA_DEPTH.varyings()
    pcf = SurfaceVariant().with_shadows("PCF", 2, ())
    assert pcf.defines()["LUCENT_SHADOW_PCF_RADIUS"] == "2" and pcf.shadowed
    assert SurfaceVariant(holdout=True).with_shadows("PCF", 2, (0,)) == SurfaceVariant(holdout=True)


def test_a_mixed_shader_compiles_both_closure_stacks_once_each():
    """A Mix of two BSDFs: the second stack is principled_material.glsl renamed (its block,
    graph functions, switches), the weights are graphs, and nothing is defined twice."""
    from lucent.core.material_ir import MathOp
    from lucent.core.scene_data import PrincipledData
    from lucent.core.shader_sources import read_source
    from lucent.core.surface.mixed_closure import renamed, second_closure_glsl

    image = ImageSample(0, True)
    second = MaterialData(
        key="b", principled=PrincipledData(metallic=1.0, coat_weight=0.5), base_color_graph=image
    )
    fac = Const((0.3,))
    material = MaterialData(
        key="a",
        principled=PrincipledData(sheen_weight=1.0),
        second=second,
        mix_weights=(MathOp("SUBTRACT", Const((1.0,)), fac), fac),
    )
    v = SurfaceVariant.for_material(material)
    d = v.defines()
    assert d["LUCENT_MIX_SHADER"] == "1"
    assert "LUCENT_PRINCIPLED_SHEEN" in d and "LUCENT_B_PRINCIPLED_SHEEN" not in d
    assert {
        "LUCENT_B_PRINCIPLED_METAL",
        "LUCENT_B_PRINCIPLED_COAT",
        "LUCENT_B_BASE_COLOR_GRAPH",
    } <= set(d)
    assert "LUCENT_PRINCIPLED_METAL" not in d
    assert (4, "MaterialBlock", "material_b_block") in v.uniform_blocks()
    assert v.texture_count == 1  # the second shader's image is a slot of the material
    glsl = v.generated_glsl()
    assert glsl.count("vec3 material_b_base_color()") == 1
    assert "float material_mix_weight_b()" in glsl
    copy = second_closure_glsl()
    assert "PrincipledLayersB principled_b_layers(" in copy
    assert "material_b_block.principled_lut" in copy  # block members keep their names
    assert "material_block" not in copy and "LUCENT_PRINCIPLED_" not in copy
    # Renaming is whole-word: the shared functions keep theirs.
    assert renamed("principled_tangent(x); ggx_e_at(principled_ggx_e)") == (
        "principled_tangent(x); ggx_e_at(principled_ggx_e)"
    )
    assert "principled_layers(" in read_source("lighting/principled_material.glsl")


def test_parallax_mapping_renames_the_uv_and_marches_before_the_graphs():
    """A Displacement that Cycles moves (MaterialData.parallax): the mesh's uv varying is
    v_uv_mesh, every graph's v_uv the displaced point's, parallax.glsl after the generated
    height; a bumped-only material keeps v_uv and has none of it."""
    height = MathOp("MULTIPLY", TexCoord("UV"), Const((0.1,)))
    bumped = MaterialData("bumped", bump_graph=height, bump=(1.0, 1.0, 0.1))
    mapped = MaterialData("mapped", bump_graph=height, bump=(1.0, 1.0, 0.1), parallax=(-0.05, 0.05))
    plain, pom = (SurfaceVariant.for_material(m) for m in (bumped, mapped))
    assert "LUCENT_PARALLAX" not in plain.defines() and plain.parallax_prelude() == ""
    assert ("smooth", "VEC2", "v_uv") in plain.varyings()
    d = pom.defines()
    assert d["LUCENT_PARALLAX"] == "1"
    assert (float(d["LUCENT_PARALLAX_LOW"]), float(d["LUCENT_PARALLAX_HIGH"])) == (-0.05, 0.05)
    assert ("smooth", "VEC2", "v_uv_mesh") in pom.varyings()
    assert "#define v_uv (v_uv_mesh + lucent_parallax_uv)" in pom.parallax_prelude()
    assert pom.after_generated()[-1] == "surface/parallax.glsl"


def test_the_relief_march_stops_early_unless_a_lookup_takes_implicit_derivatives():
    """parallax_early_exit: a height from the mesh's UV (explicit gradients) or a procedure
    lets the marches stop; an image read at another vector's x, y (its own derivatives) does
    not."""
    from lucent.core.material_ir import ImageSample

    def variant(height):
        data = MaterialData("m", bump_graph=height, bump=(1.0, 1.0, 0.1), parallax=(-0.05, 0.05))
        return SurfaceVariant.for_material(data)

    by_uv = variant(ImageSample(slot=0, srgb=False))
    by_vector = variant(ImageSample(slot=0, srgb=False, vector=TexCoord("OBJECT")))
    closest = variant(
        ImageSample(slot=0, srgb=False, vector=TexCoord("OBJECT"), interpolation="Closest")
    )
    procedure = variant(MathOp("MULTIPLY", TexCoord("UV"), Const((0.1,))))
    assert (
        by_uv.parallax_early_exit and procedure.parallax_early_exit and closest.parallax_early_exit
    )
    assert not by_vector.parallax_early_exit
    assert "LUCENT_PARALLAX_EARLY_EXIT" in by_uv.defines()
    assert "LUCENT_PARALLAX_EARLY_EXIT" not in by_vector.defines()
