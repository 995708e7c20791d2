"""Planning: the snapshot and the settings become the frame graph, before any GPU work.

This is the one place where "skip what the scene does not need" is decided. It works in two
steps, both pure NumPy:
1. the frame's data (FramePlan): visible instances, the shadow methods' plans, the shadow-map
   layout and the draws with their shader variants;
2. the graph: each planning rule adds the nodes of its passes. FRAME_RULES run once, before
   the samples; SAMPLE_RULES once per AA sample, in order (a sample's masks, then its
   surfaces); POST_RULES once after the last sample (post-processing plugs in there).
A rule sees the graph, the FramePlan and the settings; a pass nobody needs is a node no rule
adds, so it costs nothing and allocates nothing. Planning never imports a pass module.
"""

from dataclasses import dataclass, field, replace

import numpy as np

from .aa_pattern import sample_offsets
from .aovs import material_aov_graphs, written_aovs
from .blocks import KIND_CODES
from .culling import instances_in_view
from .graph.frame_graph import FrameGraph
from .light_discs import needs_light_discs
from .light_groups import group_outputs, in_pass_groups, with_emission_group
from .light_table import LightPlan, cached_light_plan, mask_slots
from .limits import MASK_LIGHTS_MAX, MAX_SHADOW_MAPS, MAX_SHADOW_PAGES, MAX_SHADOW_TILES
from .occlusion_culling import plan_occlusion
from .passes import MATERIAL_PASS_ORDER, written_material_passes
from .post.post_plan import plan_post
from .shadows.map_plan import (
    SHADOW_ATLAS,
    ShadowLayout,
    plan_shadow_maps,
    plan_shadows,
    world_boxes,
)
from .shadows.planar_plan import PlanarPlan, plan_planar, plan_planar_masks
from .shadows.visibility_plan import SHADOW_VISIBILITY, evaluates_once, plan_shadow_visibility
from .shadows.volume_plan import VolumePlan, plan_volume_masks, plan_volumes
from .surface.cryptomatte_plan import plan_cryptomatte_sample
from .surface.data_plan import plan_data_passes
from .surface.decoupled_plan import decouples, plan_decoupled_sample
from .surface.hiz_plan import plan_occlusion_culling
from .surface.instancing import group_instances, instancing_allowed
from .surface.surface_plan import plan_camera_depth, plan_draws, plan_sample
from .texture_budget import plan_texture_levels
from .variant import SurfaceVariant
from .world.occlusion_plan import occlusion_slot, plan_world_occlusion
from .world.sky_plan import SkyLayout, plan_sky
from .world.world_nodes import WORLD_IRRADIANCE, WORLD_SPECULAR
from .world.world_plan import plan_world_light, world_light_mode


@dataclass
class FramePlan:
    """What the passes of one frame share: decided once, read by the nodes' passes."""

    draws: list = field(default_factory=list)  # [DrawItem], nearest first
    sample_offsets: np.ndarray = None  # (samples, 2) sub-pixel offsets in pixels
    culled_count: int = 0
    triangle_count: int = 0
    shadows: ShadowLayout = None
    volumes: VolumePlan = None  # shadow_method VOLUME only
    planar: PlanarPlan = None  # shadow_method PLANAR only
    warnings: list = field(default_factory=list)
    texture_drops: dict = field(default_factory=dict)  # texture key -> mip levels left out
    texture_bytes: int = 0  # GPU memory of the frame's image atlases
    light_disc_samples: int = 0  # glossy directions over each sized light (0: none sized)
    world: str = "NONE"  # how surfaces see the world (world_plan.world_light_mode)
    world_lobe_samples: int = 0  # MAP: glossy directions per lobe (0: the split sum)
    world_occlusion: int = -1  # the mask sampler slot of the world's occlusion (-1: none)
    material_passes: tuple = ()  # the material passes the surfaces also write (passes.py)
    aovs: tuple = ()  # the shader AOVs the surfaces also write (aovs.ShaderAov)
    # The light groups the surfaces also write (light_groups.in_pass_groups), and theirs.
    light_groups: tuple = ()
    group_outputs: object = None  # light_groups.LightGroupOutputs, without an emission
    occlusion: object = None  # occlusion_culling.OcclusionPlan where occluders hide draws
    decoupled: bool = False  # shaded once a pixel (surface/decoupled_plan.py)
    sky: SkyLayout = None  # the occlusion's sky maps (method SKY_MAPS), or None: GTAO
    # The camera's lens where its depth of field is gathered (post/post_plan.py): the samples
    # then look through the lens's centre.
    dof_lens: object = None
    lights: LightPlan = None  # how the surfaces read the lights (light_table.py)
    mask_slots: int = MASK_LIGHTS_MAX  # screen-mask sampler slots (the light table takes one)
    # Where the shadows are looked up once a pixel (shadows/visibility_plan.py), each light's
    # slot of the visibility; () where at every sample.
    shadow_once: tuple = ()

    @property
    def mask_lights(self) -> list:
        """Lights shadowed through screen-space masks (volumes or planar), in mask order."""
        if self.volumes is not None:
            return sorted(self.volumes.volumes)
        if self.planar is not None:
            return list(self.planar.lights)
        return []


def _visible(snapshot, view_projection):
    """(in the view, and in it and seen by camera rays) per instance."""
    instances = snapshot.instances
    visible = instances_in_view(snapshot, range(len(instances)), view_projection)
    seen = np.array([i.visible_camera for i in instances], dtype=bool) & visible
    return visible, seen


def _shadow_plans(frame, snapshot, camera, settings, seen):
    """The shadow methods' plans, then the map layout (which lights and casters get maps)."""
    casters_for = None
    if settings.shadow_method == "VOLUME" and snapshot.instances:
        boxes = world_boxes(snapshot, range(len(snapshot.instances))).reshape(-1, 3)
        radius = float(np.linalg.norm(boxes.max(axis=0) - boxes.min(axis=0))) + 1.0
        frame.volumes = plan_volumes(snapshot, camera.is_orthographic, radius, frame.mask_slots)
        frame.warnings.extend(frame.volumes.warnings)
        casters_for = frame.volumes.map_casters
    if settings.shadow_method == "PLANAR":
        frame.planar = plan_planar(snapshot, np.flatnonzero(seen), frame.mask_slots)
        frame.warnings.extend(frame.planar.warnings)
        casters_for = {}  # planar shadows replace the maps
    frame.shadows = plan_shadows(
        snapshot,
        camera.frame_view_projection,
        np.flatnonzero(seen),
        settings.shadow_map_size,
        casters_for,
        camera.view_matrix,
        camera if settings.shadow_resolution == "SCREEN" else None,
    )
    if frame.shadows.dropped:
        frame.warnings.append(
            f"the shadow atlas holds {MAX_SHADOW_MAPS} maps and {MAX_SHADOW_TILES} tiles (a "
            "point light takes six); these lights cast no shadows: "
            + ", ".join(frame.shadows.dropped)
        )
    if frame.shadows.reduced:
        frame.warnings.append(
            f"the shadow maps need more than {MAX_SHADOW_PAGES} atlas layers of "
            f"{settings.shadow_map_size}²: the largest were halved to fit"
        )


def texture_levels(snapshot, settings) -> tuple:
    """({texture key: mip levels left out}, GPU bytes, warnings) at the scene's texture budget:
    the renderer's, once a frame (the world's bake reads its images at these levels too)."""
    return plan_texture_levels(list(snapshot.textures.values()), settings.texture_budget_mb * 2**20)


def plan_frame_data(snapshot, camera, settings, levels=None) -> FramePlan:
    """`levels`: texture_levels(snapshot, settings), where the caller has them already."""
    frame = FramePlan()
    frame.dof_lens = camera.lens if settings.dof_gather is not None else None
    visible, seen = _visible(snapshot, camera.projection_matrix @ camera.view_matrix)
    frame.culled_count = int((~visible).sum())
    # A part of a frame (a tile, a border) plans what the frame's other parts must share (the
    # shadow maps, the lights' discs, the occlusion) from what the whole frame sees; only its
    # draws are culled to the part.
    part = camera.frame_projection is not None
    frame_seen = _visible(snapshot, camera.frame_view_projection)[1] if part else seen
    frame.mask_slots = mask_slots(snapshot.lights)
    _shadow_plans(frame, snapshot, camera, settings, frame_seen)
    frame.lights = cached_light_plan(snapshot, settings)
    frame.warnings.extend(frame.lights.warnings)
    mapped = bool(frame.shadows.layers)
    light_kinds = tuple(KIND_CODES[light.kind] for light in snapshot.lights)
    # Glossy lobes integrate over the lights' discs only where one is big enough to matter.
    sized = needs_light_discs(snapshot, frame_seen)
    disc_samples = settings.light_size_samples if sized else 0
    frame.light_disc_samples = disc_samples
    frame.world = world_light_mode(snapshot)
    frame.world_lobe_samples = settings.world_lobe_samples if frame.world == "MAP" else 0
    mask_lights = frame.mask_lights
    frame.world_occlusion = occlusion_slot(frame, settings, bool(frame_seen.any()))
    frame.material_passes = written_material_passes(settings.data_passes)
    asked = [k for k in MATERIAL_PASS_ORDER if k in settings.data_passes]
    if len(asked) > len(frame.material_passes):
        frame.warnings.append(
            f"at most {len(frame.material_passes)} of the colour, light and shadow passes are "
            f"written beside the colour; left out: {', '.join(asked[len(frame.material_passes) :])}"
        )
    crypto = settings.cryptomatte
    if crypto is not None and crypto.asked_depth:
        frame.warnings.append(
            f"Cryptomatte: {crypto.depth} levels are written ({crypto.asked_depth} asked for)"
        )
    frame.aovs = written_aovs(settings.aovs, frame.material_passes)
    if len(settings.aovs) > len(frame.aovs):
        left_out = ", ".join(aov.name for aov in settings.aovs[len(frame.aovs) :])
        frame.warnings.append(
            f"at most {len(frame.aovs)} shader AOVs are written beside the colour"
            f"{' and the material passes' if frame.material_passes else ''}; left out: {left_out}"
        )
    frame.shadow_once = evaluates_once(frame, settings, camera, len(snapshot.lights))
    frame.light_groups = in_pass_groups(snapshot, settings, frame)
    frame.group_outputs = group_outputs(snapshot, frame.light_groups)
    if frame.world_occlusion >= 0 and settings.world_occlusion_method == "SKY_MAPS":
        frame.sky = plan_sky(snapshot)
        if frame.sky is None:
            frame.world_occlusion = -1  # nothing casts shadows: nothing occludes the sky

    # (material, receives shadows, light groups) -> variant: once, not once per instance
    variants = {}

    def variant_for(index, material):
        # Planar shadows fall on marked receivers only.
        receives = frame.planar is None or index in frame.planar.receivers
        groups = with_emission_group(
            frame.group_outputs, frame.light_groups, snapshot.instances[index], material
        )
        key = (id(material), receives, groups)
        if key in variants:
            return variants[key][1]
        variant = SurfaceVariant.for_material(material)
        if receives:
            variant = variant.with_shadows(
                settings.shadow_filter if mapped else None,
                settings.shadow_kernel_radius,
                mask_lights,
                once=frame.shadow_once,
            )
        variant = variant.with_lights(light_kinds, disc_samples, frame.lights.table).with_world(
            frame.world, frame.world_lobe_samples, frame.world_occlusion
        )
        if frame.material_passes:
            variant = replace(variant, material_passes=frame.material_passes)
        if frame.aovs and not variant.holdout:
            variant = replace(variant, aovs=_aov_variant(material, frame.aovs))
        if groups is not None:
            variant = replace(variant, light_groups=groups)
        variants[key] = (material, variant)  # the material kept: its id stays its own
        return variant

    holdout = SurfaceVariant(holdout=True, light_groups=frame.group_outputs)
    frame.draws = plan_draws(snapshot, seen, camera, variant_for, holdout)
    if instancing_allowed(frame, settings):
        frame.draws = group_instances(frame.draws)
    frame.triangle_count = sum(d.triangle_count for d in frame.draws)
    # Nothing to draw in the frame: every AA sample would be the same flat background, so one.
    samples = max(1, int(settings.aa_samples)) if frame.draws or frame_seen.any() else 1
    frame.sample_offsets = frame_sample_offsets(samples, settings)
    frame.occlusion = _occlusion_plan(snapshot, camera, settings, frame)
    frame.decoupled = decouples(frame, settings, camera)
    levels = levels if levels is not None else texture_levels(snapshot, settings)
    frame.texture_drops, frame.texture_bytes, budget_warnings = levels
    frame.warnings.extend(budget_warnings)
    return frame


def _occlusion_plan(snapshot, camera, settings, frame):
    """Occlusion culling's plan (occlusion_culling.py), where it is on and exact: not through
    a lens (each sample's view would move the occluders differently from the rectangles)."""
    if not settings.occlusion_culling or camera.lens is not None:
        return None
    # The samples' jitter, and a pixel for rasterisation's rounding.
    margin = float(np.abs(frame.sample_offsets).max(initial=0.0)) + 1.0
    return plan_occlusion(
        snapshot,
        frame.draws,
        camera.projection_matrix @ camera.view_matrix,
        camera.width,
        camera.height,
        margin,
        lambda draw: draw.variant.alpha is None and not draw.variant.parallax_mapped,
    )


def _aov_variant(material, aovs) -> tuple:
    """(is colour, graph or None) per frame AOV for a material (None: the default one)."""
    graphs = material_aov_graphs(material, aovs) if material is not None else (None,) * len(aovs)
    return tuple((aov.is_color, graph) for aov, graph in zip(aovs, graphs, strict=True))


def frame_sample_offsets(samples: int, settings) -> np.ndarray:
    """This render's sub-pixel offsets. A frame drawn in parts (motion blur's time steps,
    the viewport's progressive redraws: RenderSettings.sample_base / sample_total) takes its
    part of the whole frame's pattern, so the parts together sample what one render of
    every sample would, rather than each repeating the pattern of its own count."""
    base, total = int(settings.sample_base), int(settings.sample_total)
    if total < base + samples:
        return sample_offsets(samples, settings.filter_size)
    return sample_offsets(total, settings.filter_size)[base : base + samples]


# Planning rules, in the order their passes run. Each is `rule(graph, frame, settings)`
# (SAMPLE_RULES also get the sample index; a mask rule returns the masks it writes).
FRAME_RULES = (
    plan_world_light,
    plan_shadow_maps,
    plan_camera_depth,
    plan_data_passes,
    plan_shadow_visibility,
    plan_occlusion_culling,
)
MASK_RULES = (plan_volume_masks, plan_planar_masks, plan_world_occlusion)
POST_RULES = (plan_post,)


def plan_frame(snapshot, camera, settings, levels=None) -> FrameGraph:
    frame = plan_frame_data(snapshot, camera, settings, levels)
    samples = len(frame.sample_offsets)
    graph = FrameGraph(width=camera.width, height=camera.height, samples=samples, frame=frame)
    for rule in FRAME_RULES:
        rule(graph, frame, settings)
    atlas = (SHADOW_ATLAS,) if SHADOW_ATLAS in graph.targets else ()
    if SHADOW_VISIBILITY in graph.targets:  # the samples read it, some also the atlas
        atlas += (SHADOW_VISIBILITY,)
    world = (WORLD_IRRADIANCE, WORLD_SPECULAR) if WORLD_SPECULAR in graph.targets else ()
    for sample in range(samples):
        masks = ()
        for rule in MASK_RULES:
            masks += rule(graph, frame, settings, sample)
        if frame.decoupled:  # shaded once a pixel, each sample's coverage resolved
            plan_decoupled_sample(graph, frame, settings, sample, (*atlas, *world), masks)
        else:
            plan_sample(graph, frame, settings, sample, reads=(*atlas, *world), masks=masks)
        plan_cryptomatte_sample(graph, frame, settings, sample)
    for rule in POST_RULES:
        rule(graph, frame, settings)
    graph.validate()
    return graph
