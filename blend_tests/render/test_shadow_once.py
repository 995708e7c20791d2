"""Shadows looked up once a pixel (Render > Shadows > Evaluate: Once a Pixel;
core/shadows/visibility_plan.py): against the frame that looks them up at every AA sample,
and against Cycles' soft shadows."""

import json

import pytest

from devkit import soft_shadow_scene as soft
from devkit.comparison_scene import LIGHT_CASES, build_scene
from devkit.render_io import render_passes


def _shadowed_scene():
    """The comparison scene under a point light of 0.3 m radius casting PCSS shadows."""
    light = dict(LIGHT_CASES["point"][0], shadow_soft_size=0.3)
    scene = build_scene("LUCENT", light=light, size=(128, 96), shadows=True)
    scene.lucent.aa_samples = 8
    return scene


def test_once_a_pixel_is_the_frame_shaded_at_every_sample_but_at_edges(tmp_path, monkeypatch):
    stats_file = tmp_path / "stats.jsonl"
    monkeypatch.setenv("LUCENT_STATS", str(stats_file))
    scene = _shadowed_scene()
    every = render_passes(scene, tmp_path, "every")["Combined"][..., :3]
    scene.lucent.shadow_evaluation = "PIXEL"
    once = render_passes(scene, tmp_path, "once")["Combined"][..., :3]
    passes = [p["name"] for p in json.loads(stats_file.read_text().splitlines()[-1])["passes"]]
    assert "shadow_visibility" in passes and "data_passes" in passes
    relative = abs(once - every).mean(axis=-1) / every.mean()
    print(
        f"\nonce against every sample: mean {100 * relative.mean():.3f} %, "
        f"worst 1 % {100 * float(sorted(relative.ravel())[-len(relative.ravel()) // 100]):.2f} %"
    )
    assert relative.mean() < 0.005
    # All but the silhouettes' and the shadows' edges (measured 96.8 % of the pixels at 128 x 96).
    assert (relative < 0.01).mean() > 0.95
    assert relative.max() > 1e-4  # it is another frame: the centres' shadows


@pytest.mark.slow
@pytest.mark.parametrize("case", ["point_r0.6", "area_1.5m"])
def test_once_a_pixel_keeps_the_soft_shadows_near_cycles(case, tmp_path):
    """Inside the shadowed region against Cycles (docs/SHADOWS.md "Once a pixel"): at most a
    point of error more than at every sample (measured: 11.21 against 10.92 %, 8.56 against
    7.94 %: the four turns of the filter's taps a pixel averages, of its eight samples')."""
    reference, region = soft.cycles_reference(tmp_path, case, samples=256)
    every = soft.region_error(soft.render_engine(tmp_path, case), reference, region)
    once = soft.region_error(
        soft.render_engine(tmp_path, case, shadow_evaluation="PIXEL"), reference, region
    )
    print(f"{case}: once a pixel {100 * once:.2f} %, every sample {100 * every:.2f} %")
    assert every < once <= every + 0.01


def test_the_shadows_panel_draws_the_evaluation():
    from types import SimpleNamespace

    import lucent.ui as ui
    from devkit.builders import empty_scene
    from devkit.panels import PanelRecorder

    scene = empty_scene(8, 8)
    body = []
    ui.LUCENT_PT_shadows.draw(
        SimpleNamespace(layout=PanelRecorder(body)), SimpleNamespace(scene=scene)
    )
    assert "shadow_evaluation" in body
    assert scene.lucent.shadow_evaluation == "SAMPLE"  # the default: every sample, as before
