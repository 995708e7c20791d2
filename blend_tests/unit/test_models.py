"""core/models.py is the one definition of the lighting models: everything names its tables."""

import importlib

from lucent.core import models


def test_every_model_parameter_is_defined_and_packed_or_an_option():
    for model in (*models.DIFFUSE_MODELS.values(), *models.SPECULAR_MODELS.values()):
        for name in model.parameters:
            parameter = models.PARAMETERS[name]
            assert (parameter.slot is None) == (parameter.kind == "BOOL"), name
        assert model.role in ("DIFFUSE", "SPECULAR")


def test_every_model_has_its_float64_twin():
    for model in (*models.DIFFUSE_MODELS.values(), *models.SPECULAR_MODELS.values()):
        if model.id == "NONE":
            continue
        module, function = model.twin.split(".")
        twin = importlib.import_module(f"lucent.reference.{module}")
        assert callable(getattr(twin, function)), model.twin
        # The GLSL function the model calls has the twin's name.
        assert function in model.glsl(frozenset(model.options)) or function + "_" in model.glsl(
            frozenset()
        )


def test_enum_items_and_panel_lists_come_from_the_tables():
    assert [i[0] for i in models.enum_items(models.DIFFUSE_MODELS)] == [
        "LAMBERT",
        "OREN_NAYAR",
        "MINNAERT",
    ]
    assert models.visible_parameters("LAMBERT", "NONE") == [
        "diffuse_model",
        "diffuse_weight",
        "specular_model",
        "environment_mapping",
        "shading_method",
    ]
    embm = models.visible_parameters("LAMBERT", "NONE", "EMBM")
    assert embm[3:6] == ["environment_mapping", "reflectivity", "embm_scale"]
    assert "embm_scale" not in models.visible_parameters("LAMBERT", "NONE", "REFLECT")
    shown = models.visible_parameters("MINNAERT", "WARD_ANISO")
    assert {"minnaert_m", "ward_sigma_x", "ward_sigma_y", "anisotropy_direction"} <= set(shown)
    assert set(models.model_setting_names()) >= set(models.PARAMETERS)


def test_material_data_has_every_setting_with_the_same_default():
    from lucent.core.scene_data import MaterialData

    data = MaterialData("x")
    for name in models.model_setting_names():
        assert hasattr(data, name), name
    for name in (
        "minnaert_m",
        "exponent",
        "ward_sigma",
        "ward_exact",
        "energy_normalized",
        "reflectivity",
        "embm_scale",
    ):
        assert getattr(data, name) == models.PARAMETERS[name].default, name
