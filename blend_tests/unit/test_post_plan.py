"""Planning the post passes (core/post/post_plan.py, pure Python): nothing without an effect;
the dual chain's levels exact halves of its canvas, the frame centred on it; the thesis chain's
1/16 image; the post-only graph of a frame drawn in motion steps."""

from devkit import synthetic as syn
from lucent.core.plan import plan_frame
from lucent.core.post.post_options import BloomOptions, ExposureOptions
from lucent.core.post.post_plan import POST_COLOR, POST_INPUT, plan_post_graph
from lucent.reference.bloom import chain_length, dual_canvas


def _graph(**settings):
    return plan_frame(syn.demo_snapshot(), syn.camera(), syn.settings(aa_samples=2, **settings))


def test_no_effect_plans_no_post_pass():
    graph = _graph()
    assert graph.color_output == "accumulation"
    assert not [n for n in graph.nodes if n.name.startswith(("bloom", "exposure", "post"))]


def test_the_dual_chain_halves_its_canvas_exactly():
    graph = _graph(bloom=BloomOptions(size=0.5))
    levels = chain_length(graph.width, graph.height, 0.5)
    canvas, offset = dual_canvas(graph.width, graph.height, levels)
    assert canvas[0] % 2**levels == 0 and canvas[1] % 2**levels == 0
    assert 0 <= offset[0] < 2**levels and abs(2 * offset[0] + graph.width - canvas[0]) <= 1
    for level in range(1, levels + 1):
        spec = graph.targets[f"bloom_down[{level}]"]
        assert spec.size == (canvas[0] >> level, canvas[1] >> level)
    downs = [n for n in graph.nodes if n.kind == "bloom_down"]
    assert [n.karis for n in downs] == [False] * levels  # Scatter: the light it took
    assert graph.color_output == POST_COLOR and graph.nodes[-1].bloom_offset == offset
    add = _graph(bloom=BloomOptions(scatter=False))
    assert [n.karis for n in add.nodes if n.kind == "bloom_down"][:2] == [True, False]


def test_the_chain_keeps_its_coarsest_level_four_texels_deep():
    assert chain_length(480, 270, 1.0) == 6  # 270 / 2^6 = 4.2
    assert chain_length(480, 270, 0.05) == 3  # floor(log2(13.5))
    assert chain_length(4, 4, 1.0) == 1


def test_the_thesis_chain_and_the_meter_work_at_a_sixteenth():
    graph = _graph(
        bloom=BloomOptions(method="THESIS"), auto_exposure=ExposureOptions(), color_grade="SEPIA"
    )
    quarter = (-(-graph.width // 4), -(-graph.height // 4))
    assert graph.targets["bloom_box"].size == quarter
    assert graph.targets["exposure_meter"].size == quarter
    kinds = [n.kind for n in graph.nodes if n.sample is None][-5:]
    assert kinds == ["bloom_box", "bloom_blur", "bloom_blur", "exposure_meter", "post_composite"]


def test_the_post_only_graph_starts_from_its_input():
    graph = plan_post_graph(64, 48, syn.settings(color_grade="GREYSCALE"))
    assert [n.name for n in graph.nodes] == ["post_composite"]
    assert graph.nodes[0].reads == (POST_INPUT,) and graph.targets[POST_INPUT].persistent


def test_a_gathered_depth_of_field_draws_the_samples_through_the_lens_centre():
    """With a lens and the gather: the camera depth (planned here without a Depth pass), the
    gather over the accumulated colour; the frame keeps the lens for it."""
    from dataclasses import replace

    from lucent.core.camera_lens import LensData
    from lucent.core.post.post_options import DofGatherOptions

    lens = LensData(aperture_radius=0.02, focus_distance=3.0)
    camera = replace(syn.camera(), lens=lens)
    settings = syn.settings(aa_samples=2, dof_gather=DofGatherOptions())
    graph = plan_frame(syn.demo_snapshot(), camera, settings)
    assert graph.frame.dof_lens == lens and graph.color_output == "dof_color"
    names = [n.name for n in graph.nodes]
    assert names[-5:] == [
        "dof_camera_depth",
        "dof_near_depth",
        "dof_tile_max",
        "dof_neighbor_max",
        "dof_gather",
    ]
    assert graph.nodes[-1].reads == ("accumulation", "dof_depth", "dof_neighbors")
    # Without the gather, the lens is the samples' (accumulation): no post pass.
    plain = plan_frame(syn.demo_snapshot(), camera, syn.settings(aa_samples=2))
    assert plain.frame.dof_lens is None and plain.color_output == "accumulation"


def test_the_trail_comes_last_and_is_kept_by_its_pass():
    graph = _graph(trail_alpha=0.5, color_grade="SEPIA")
    assert [n.name for n in graph.nodes][-2:] == ["post_composite", "trail"]
    assert graph.targets["trail_color"].persistent and graph.color_output == "trail_color"
