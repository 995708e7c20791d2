"""Planning without Blender: which passes and targets a frame graph holds for a scene, and
that the graph checks its own wiring."""

import dataclasses

import numpy as np
import pytest

from devkit import synthetic as syn
from lucent.core.graph.frame_graph import FrameGraph, GraphError, PassNode, TargetSpec
from lucent.core.plan import FRAME_RULES, MASK_RULES, POST_RULES, plan_frame
from lucent.core.scene_data import SceneSnapshot


def names(graph):
    return [n.name for n in graph.nodes]


def test_default_frame_is_samples_and_one_accumulate():
    graph = plan_frame(
        syn.demo_snapshot([syn.point_light((2, -2, 4), shadow=False)]), syn.camera(), syn.settings()
    )
    assert names(graph) == [f"surface[{s}]" for s in range(8)] + ["accumulate[0]"]
    assert graph.color_output == "accumulation" and graph.depth_output is None
    # Nothing but what the passes use: no shadow atlas, no masks, no Z target.
    assert set(graph.targets) == {
        *(f"sample_color[{k}]" for k in range(8)),
        "scene_depth",
        "accumulation",
    }
    # The ground, and the two boxes in one instanced draw.
    assert graph.frame.culled_count == 0 and len(graph.frame.draws) == 2


def test_batches_of_eight_samples_accumulate_additively():
    graph = plan_frame(syn.demo_snapshot(), syn.camera(), syn.settings(aa_samples=20))
    accumulate = [n for n in graph.nodes if n.kind == "accumulate"]
    assert [a.count for a in accumulate] == [8, 8, 4]
    assert [a.first for a in accumulate] == [True, False, False]
    assert "accumulation" in accumulate[1].reads and "accumulation" not in accumulate[0].reads
    assert all(a.weight == pytest.approx(1 / 20) for a in accumulate)


def test_one_sample_renders_into_its_sample_target():
    graph = plan_frame(syn.demo_snapshot(), syn.camera(), syn.settings(aa_samples=1))
    assert names(graph) == ["surface[0]"] and graph.color_output == "sample_color[0]"


def test_empty_view_is_one_background_pass():
    graph = plan_frame(SceneSnapshot(), syn.camera(), syn.settings(aa_samples=8))
    assert names(graph) == ["background[0]"] and graph.samples == 1


def test_everything_culled_is_one_background_pass():
    snapshot = syn.demo_snapshot()
    for instance in snapshot.instances:
        instance.matrix_world = syn.translation(0.0, -50.0, 0.0)  # behind the camera
    graph = plan_frame(snapshot, syn.camera(), syn.settings())
    assert names(graph) == ["background[0]"] and graph.frame.culled_count == 3


def test_depth_pass_only_when_asked():
    graph = plan_frame(syn.demo_snapshot(), syn.camera(), syn.settings(use_depth_pass=True))
    assert names(graph)[0] == "depth" and graph.depth_output == "z_pass"
    assert graph.targets["z_pass"].format == "R32F"


def test_shadowed_multi_light_frame():
    lights = [
        syn.point_light((2, -2, 4)),
        syn.sun_light(),
        syn.point_light((-3, 2, 3), shadow=False),
    ]
    graph = plan_frame(syn.demo_snapshot(lights), syn.camera(), syn.settings())
    layout = graph.frame.shadows
    shadow_nodes = [n for n in graph.nodes if n.kind == "shadow_map"]
    assert len(shadow_nodes) == len(layout.layers) == 7  # a point light's 6 faces + the sun
    assert set(layout.first_layer) == {0, 1}  # the unshadowed light gets no map
    assert names(graph)[: len(shadow_nodes)] == [f"shadow[{i}]" for i in range(7)]
    surfaces = [n for n in graph.nodes if n.kind == "surface"]
    assert all("shadow_atlas" in n.reads for n in surfaces)
    assert graph.targets["shadow_atlas"].persistent
    variant = graph.frame.draws[0].variant
    assert variant.shadow_filter == "PCSS" and variant.light_kinds == (0, 1, 0)


def test_shadow_volumes_count_once_per_sample_before_its_surfaces():
    graph = plan_frame(
        syn.demo_snapshot([syn.point_light((2, -2, 4))]),
        syn.camera(),
        syn.settings(shadow_method="VOLUME", aa_samples=2),
    )
    assert [n for n in names(graph) if not n.startswith("shadow[")] == [
        "shadow_volumes[0]",
        "surface[0]",
        "shadow_volumes[1]",
        "surface[1]",
        "accumulate[0]",
    ]
    surface = next(n for n in graph.nodes if n.name == "surface[1]")
    assert "shadow_mask[0]" in surface.reads
    # The open ground plane casts through the light's map, with a warning.
    assert graph.frame.shadows.layers and any("closed casters" in w for w in graph.frame.warnings)
    assert graph.frame.draws[0].variant.mask_lights == (0,)


def test_planar_shadows_only_on_receivers():
    snapshot = syn.demo_snapshot([syn.sun_light()])
    snapshot.instances[0].shadow_receiver = True
    graph = plan_frame(snapshot, syn.camera(), syn.settings(shadow_method="PLANAR", aa_samples=1))
    assert names(graph) == ["planar_shadows[0]", "surface[0]"]
    by_instance = {d.instance_index: d.variant for d in graph.frame.draws}
    assert by_instance[0].mask_lights == (0,) and by_instance[1].mask_lights == ()
    assert not graph.frame.shadows.layers  # planar shadows replace the maps


def test_disabled_shadows_plan_no_shadow_work():
    lights = [syn.point_light((2, -2, 4), shadow=False)]
    for method in ("MAP", "VOLUME", "PLANAR"):
        graph = plan_frame(
            syn.demo_snapshot(lights), syn.camera(), syn.settings(shadow_method=method)
        )
        assert {n.kind for n in graph.nodes} == {"surface", "accumulate"}


def test_holdouts_draw_without_lights_or_shadows():
    snapshot = syn.demo_snapshot([syn.point_light((2, -2, 4))])
    snapshot.instances[1].holdout = True
    graph = plan_frame(snapshot, syn.camera(), syn.settings())
    variant = next(d.variant for d in graph.frame.draws if d.instance_index == 1)
    assert variant.holdout and not variant.shadowed and variant.light_kinds is None


def test_draws_are_nearest_first():
    settings = syn.settings(instancing=False)  # one draw per object
    graph = plan_frame(syn.demo_snapshot(), syn.camera(eye=(6.0, 0.0, 1.0)), settings)
    order = [d.instance_index for d in graph.frame.draws]
    assert order.index(2) < order.index(1)  # Box B (x = 1.5) is nearer the camera at x = 6


def test_graph_validation_catches_wiring_mistakes():
    graph = FrameGraph(width=4, height=4, samples=1)
    graph.declare("a", TargetSpec("RGBA32F"))
    graph.add(PassNode(name="reads a", reads=("a",)))
    with pytest.raises(GraphError, match="before any pass writes it"):
        graph.validate()
    graph = FrameGraph(width=4, height=4, samples=1)
    graph.add(PassNode(name="x", writes=("undeclared",)))
    with pytest.raises(GraphError, match="undeclared"):
        graph.validate()
    graph = FrameGraph(width=4, height=4, samples=1, color_output="c")
    graph.declare("c", TargetSpec("RGBA32F"))
    graph.add(PassNode(name="x", writes=("c",)))
    graph.add(PassNode(name="x", writes=("c",)))
    with pytest.raises(GraphError, match="two passes"):
        graph.validate()
    with pytest.raises(GraphError, match="declared as"):
        graph.declare("c", TargetSpec("R32F"))


def test_nodes_are_frozen_and_typed():
    graph = plan_frame(syn.demo_snapshot(), syn.camera(), syn.settings(aa_samples=2))
    node = graph.nodes[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        node.name = "other"
    assert node.kind == "surface" and node.offset == tuple(graph.frame.sample_offsets[0])
    assert np.isclose(np.sum(graph.frame.sample_offsets, axis=0), 0.0).all()  # antithetic


def test_a_frame_drawn_in_parts_samples_the_whole_frames_pattern():
    """Motion blur's steps and the viewport's progressive redraws (RenderSettings.sample_base
    / sample_total): the parts' offsets together are one render's, not each its own count's."""
    from dataclasses import replace

    from lucent.core.aa_pattern import sample_offsets
    from lucent.core.plan import frame_sample_offsets
    from lucent.core.scene_data import RenderSettings

    settings = RenderSettings(aa_samples=8, filter_size=1.5)
    whole = frame_sample_offsets(8, settings)
    np.testing.assert_array_equal(whole, sample_offsets(8, 1.5))
    parts = [
        frame_sample_offsets(n, replace(settings, sample_base=b, sample_total=8))
        for b, n in ((0, 1), (1, 3), (4, 4))
    ]
    np.testing.assert_array_equal(np.concatenate(parts), whole)
    # A part past the total it was given is drawn with its own count's pattern.
    past = replace(settings, sample_base=6, sample_total=7)
    np.testing.assert_array_equal(frame_sample_offsets(2, past), sample_offsets(2, 1.5))


def test_a_post_rule_adds_a_pass_with_one_function(monkeypatch):
    """How a later pass plugs in: one planning rule (a node of a new kind reading the colour
    and writing a target of its own) and one `*_pass.py` file executing that kind."""

    @dataclasses.dataclass(frozen=True, kw_only=True)
    class BloomNode(PassNode):
        kind = "bloom"

    def plan_bloom(graph, frame, settings):
        graph.declare("bloomed", TargetSpec("RGBA32F"))
        graph.add(BloomNode(name="bloom", reads=(graph.color_output,), writes=("bloomed",)))
        graph.color_output = "bloomed"

    from lucent.core import plan

    monkeypatch.setattr(plan, "POST_RULES", (plan_bloom,))
    graph = plan.plan_frame(syn.demo_snapshot(), syn.camera(), syn.settings(aa_samples=2))
    assert names(graph)[-2:] == ["accumulate[0]", "bloom"] and graph.color_output == "bloomed"
    assert FRAME_RULES and MASK_RULES and [r.__name__ for r in POST_RULES] == ["plan_post"]


def test_diagram_draws_every_edge():
    graph = plan_frame(syn.demo_snapshot(), syn.camera(), syn.settings(aa_samples=2))
    text = graph.diagram()
    # Two samples into the accumulate pass, which gives the Combined pass.
    assert text.startswith("flowchart") and text.count("-->") == 3
    shadowed = plan_frame(
        syn.demo_snapshot([syn.sun_light()]), syn.camera(), syn.settings(aa_samples=1)
    ).diagram()
    assert shadowed.count("-- shadow_atlas -->") == 1 and "Combined" in shadowed


def test_sky_maps_are_planned_before_the_occlusion_and_fit_the_scene():
    """World occlusion by Sky Maps: one map node per direction, then the occlusion node that
    reads their atlas; every caster's and receiver's box inside each map's clip volume. Screen
    Space plans none, nor does a black world."""
    from lucent.core.limits import SKY_DIRECTIONS
    from lucent.core.scene_data import WorldData
    from lucent.core.shadows.map_plan import world_boxes
    from lucent.core.world.sky_plan import SKY_ATLAS

    snapshot = syn.demo_snapshot([syn.point_light((2, -2, 4))])
    snapshot.world = WorldData(color=np.array([0.3, 0.3, 0.3]))
    kw = dict(aa_samples=2, world_occlusion=True)
    graph = plan_frame(
        snapshot, syn.camera(), syn.settings(world_occlusion_method="SKY_MAPS", **kw)
    )
    sky = [n for n in graph.nodes if n.kind == "sky_map"]
    occlusion = next(n for n in graph.nodes if n.kind == "world_occlusion")
    assert len(sky) == SKY_DIRECTIONS and SKY_ATLAS in occlusion.reads
    assert graph.nodes.index(sky[-1]) < graph.nodes.index(occlusion)
    corners = world_boxes(snapshot, range(len(snapshot.instances))).reshape(-1, 3)
    homogeneous = np.concatenate([corners, np.ones((len(corners), 1))], axis=1)
    for layer in graph.frame.sky.layers:
        clip = homogeneous @ layer.view_projection.T
        assert np.all(np.abs(clip[:, :3] / clip[:, 3:]) <= 1.0 + 1e-9)
    screen = plan_frame(snapshot, syn.camera(), syn.settings(world_occlusion_method="SCREEN", **kw))
    assert not [n for n in screen.nodes if n.kind == "sky_map"] and screen.frame.sky is None
    snapshot.world = WorldData(color=np.zeros(3))
    black = plan_frame(
        snapshot, syn.camera(), syn.settings(world_occlusion_method="SKY_MAPS", **kw)
    )
    assert not [n for n in black.nodes if n.kind in ("sky_map", "world_occlusion")]


def test_cryptomatte_ranks_a_batch_of_samples_at_once():
    """Each sample draws its ids into its slot of the batch; one ranks pass a batch adds them
    (surface/cryptomatte_plan.py), ping-ponging so that the last writes set 0."""
    from lucent.core.cryptomatte import CryptoOptions

    options = CryptoOptions(kinds=("object", "material"), depth=6)
    graph = plan_frame(
        syn.demo_snapshot(), syn.camera(), syn.settings(aa_samples=20, cryptomatte=options)
    )
    ids = [n for n in graph.nodes if n.kind == "cryptomatte_ids"]
    ranks = [n for n in graph.nodes if n.kind == "cryptomatte"]
    assert [n.slot for n in ids] == [s % 8 for s in range(20)]
    assert [(n.count, n.ranks_in, n.ranks_out) for n in ranks] == [(8, -1, 0), (8, 0, 1), (4, 1, 0)]
    assert ranks[0].reads == tuple(f"crypto_ids[{k}]" for k in range(8))
    assert "crypto_object[0][2]" in ranks[1].reads and "crypto_object[1][2]" in ranks[1].writes
    assert graph.data_outputs[-6:] == tuple(
        f"crypto_{kind}[0][{i}]" for kind in ("object", "material") for i in range(3)
    )
    assert all(r.weight == pytest.approx(1 / 20) for r in ranks)


def test_light_groups_are_sample_targets_beside_the_colour_accumulated_as_it():
    snapshot = syn.demo_snapshot([syn.point_light((2, -2, 4), shadow=False)])
    snapshot.lights[0].light_group = "key"
    settings = syn.settings(aa_samples=12, light_groups=("key", "rim"))
    graph = plan_frame(snapshot, syn.camera(), settings)
    assert graph.frame.light_groups == ("key", "rim")
    first = graph.nodes[0]
    assert first.writes[:3] == ("sample_color[0]", "group_sample[0][0]", "group_sample[1][0]")
    accumulate = [n for n in graph.nodes if n.kind == "accumulate"]
    assert [(a.group, a.count) for a in accumulate] == [
        (-1, 8),
        (0, 8),
        (1, 8),
        (-1, 4),
        (0, 4),
        (1, 4),
    ]
    assert graph.group_outputs == ("group_accumulation[0]", "group_accumulation[1]")
    draw = graph.frame.draws[0].variant
    assert draw.light_groups.of_lights == (0,) and draw.light_groups.world == -1
    assert [name for _t, name in draw.fragment_outputs()][:3] == [
        "out_color",
        "out_group_0",
        "out_group_1",
    ]


def test_shadows_once_a_pixel_are_one_visibility_pass_the_samples_read():
    lights = [
        syn.point_light((2, -2, 4)),
        syn.sun_light(),
        syn.point_light((-3, 2, 3), shadow=False),
    ]
    snapshot = syn.demo_snapshot(lights)
    graph = plan_frame(snapshot, syn.camera(), syn.settings(shadow_evaluation="PIXEL"))
    assert graph.frame.shadow_once
    visibility = [n for n in graph.nodes if n.kind == "shadow_visibility"]
    assert len(visibility) == 1 and visibility[0].turns == 4
    # The two lights with maps, in one layer; the third casts no shadow.
    assert graph.frame.shadow_once == (0, 1, -1)
    assert visibility[0].layer_lights == ((0, 1, -1, -1),)
    data = names(graph).index("data_passes")  # the pixels' centres, for it alone
    assert data < names(graph).index("shadow_visibility") < names(graph).index("surface[0]")
    surfaces = [n for n in graph.nodes if n.kind == "surface"]
    assert all("shadow_visibility" in n.reads for n in surfaces)
    variant = graph.frame.draws[0].variant
    assert variant.shadow_once and variant.shadow_filter is None and not variant.shadowed
    assert ("FLOAT_2D_ARRAY", "shadow_visibility") in [(t, n) for _u, t, n in variant.samplers()]
    # Asked for Normal too: one data pass serves both.
    both = plan_frame(
        snapshot, syn.camera(), syn.settings(shadow_evaluation="PIXEL", data_passes=("normal",))
    )
    assert names(both).count("data_passes") == 1
    # Not where a sample sees another way: one sample, shaded once a pixel, shadow volumes.
    for settings in (
        syn.settings(shadow_evaluation="PIXEL", aa_samples=1),
        syn.settings(shadow_evaluation="PIXEL", aa_shading="PIXEL"),
        syn.settings(shadow_evaluation="PIXEL", shadow_method="VOLUME"),
        syn.settings(),
    ):
        graph = plan_frame(snapshot, syn.camera(), settings)
        assert not graph.frame.shadow_once
        assert "shadow_visibility" not in names(graph)


def test_a_blended_dithered_or_per_vertex_surface_keeps_its_shadows_at_every_sample():
    from lucent.core.variant import SurfaceVariant

    opaque = SurfaceVariant(principled=())
    assert opaque.with_shadows("PCSS", 1, (), once=(0, -1)).shadow_once == (0, -1)
    assert (
        "if (i == 0) {\n    return 0;"
        in opaque.with_shadows("PCSS", 1, (), once=(0, -1)).generated_glsl()
    )
    for variant in (
        SurfaceVariant(principled=(), alpha="BLENDED", alpha_graph=0.5),
        SurfaceVariant(principled=(), alpha="HASHED", alpha_graph=0.5),
        SurfaceVariant(shading="GOURAUD"),
    ):
        kept = variant.with_shadows("PCSS", 1, (), once=(0,))
        assert not kept.shadow_once and kept.shadow_filter == "PCSS"
    assert not opaque.with_shadows(None, 1, (), once=(0,)).shadow_once  # no maps: nothing
