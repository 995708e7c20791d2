"""The world's graph baked into an equirectangular radiance map, before the frame is planned:
a sun taken out of it (world_sun.py) is a light the plan must know (its shadow maps, the
light block). Owned by the renderer and kept until the world's graph, its images or the sun
threshold change (their keys hold a checksum of the pixels); the world-light pass makes its
maps from `radiance`, the bake with the sun's excess taken out."""

import math

import gpu
import numpy as np

from ...reference.world_light import box_downsample
from ..gpu.readback import read_texture
from ..limits import MAX_LIGHTS, SAMPLED_BAKE_MAX_WIDTH
from ..scene_data import LightData
from .world_shader import world_color_info
from .world_sun import extract_suns

# The split sum's bake: 512 x 256 texels (0.7 degrees), finer than its sharpest prefiltered
# level needs (camera rays read the images themselves).
BAKE_SIZE = (512, 256)
# The bake averaged down for the exact cosine convolution and the sky maps' shares.
COARSE_SIZE = (128, 64)
SUN_NAME = "world sun"


def bake_size(world, textures, sampled) -> tuple:
    """(width, height) of the bake: BAKE_SIZE for the split sum; for sampled lobes the widest
    of the world's images, a power of two from 512 to SAMPLED_BAKE_MAX_WIDTH."""
    if not sampled:
        return BAKE_SIZE
    widest = max((textures[k].shape[1] for k in world.texture_slots), default=BAKE_SIZE[0])
    width = 1 << int(np.floor(np.log2(max(widest, 1))))
    width = int(np.clip(width, BAKE_SIZE[0], SAMPLED_BAKE_MAX_WIDTH))
    return width, width // 2


class WorldBake:
    def __init__(self, renderer):
        self.renderer = renderer
        self.key = None  # what `radiance` was baked from
        self.radiance = None  # (height, width, 3) float64, the sun's excess taken out
        self.suns = []  # [world_sun.WorldSun], brightest first
        self.count = 0  # bakes made (tests, stats)
        self.lights_made = 0  # suns the last frame got as lights (stats)
        self._coarse = None  # radiance averaged down to COARSE_SIZE, made when first asked
        # (snapshot, what its suns came from, the snapshot with them): a redraw of the same
        # snapshot gets the same copy, so what planning keeps in it (SceneSnapshot.derived:
        # the light grid) is not derived again each redraw.
        self._lit = None

    def free(self):
        self.key = self.radiance = self._coarse = self._lit = None
        self.suns = []

    def coarse_radiance(self) -> np.ndarray:
        """`radiance` averaged down to COARSE_SIZE (solid-angle weighted): what the irradiance
        map convolves and the sky maps' shares are summed from, once per bake."""
        if self._coarse is None:
            self._coarse = box_downsample(self.radiance, *COARSE_SIZE)
        return self._coarse

    def with_sun(self, snapshot, settings, drops) -> tuple:
        """(`snapshot` with the world's suns among its lights where any are taken out, warnings);
        `drops`: the frame's texture levels (plan.texture_levels). The snapshot is copied, not
        changed: the viewport keeps it between frames."""
        world = snapshot.world
        self.lights_made = 0
        if world.graph is None or not snapshot.instances:
            return snapshot, []
        self.prepare(snapshot, settings, drops)
        room = max(MAX_LIGHTS - len(snapshot.lights), 0)
        suns, warnings = self.suns[:room], []
        if len(self.suns) > room:
            warnings.append(
                f"{len(self.suns) - room} of the world's suns cast no light: a frame has at "
                f"most {MAX_LIGHTS} lights (the world's maps no longer hold their light)"
            )
        self.lights_made = len(suns)
        if not suns:
            return snapshot, warnings
        made_from = (self.count, len(suns), world.sun_angle, world.sun_shadow)
        if self._lit is not None and self._lit[0] is snapshot and self._lit[1] == made_from:
            return self._lit[2], warnings
        lights = [
            LightData(
                kind="SUN",
                position=np.zeros(3),
                axis=-sun.direction,
                intensity=sun.irradiance.copy(),
                # Blender's Sun Angle, as EEVEE reads it: each region's own extent made the
                # studio HDRI's coated sphere worse (docs/WORLD.md).
                angular_radius=math.tan(0.5 * world.sun_angle),
                casts_shadow=world.sun_shadow,
                name=SUN_NAME if k == 0 else f"{SUN_NAME} {k + 1}",
                light_group=world.light_group,  # the world's light (core/light_groups.py)
            )
            for k, sun in enumerate(suns)
        ]
        lit = snapshot.replace(lights=[*snapshot.lights, *lights])
        self._lit = (snapshot, made_from, lit)
        return lit, warnings

    def prepare(self, snapshot, settings, drops):
        """Bake the world where its graph, images or their levels (`drops`), or the suns'
        threshold or count (World > Sun > Lights) changed."""
        world = snapshot.world
        sampled = settings.world_lobe_samples > 0
        levels = tuple(drops.get(k, 0) for k in world.texture_slots)
        threshold = world.sun_threshold
        count = settings.world_suns if threshold > 0.0 else 0
        key = (world.graph, world.texture_slots, levels, sampled, threshold, count)
        if key == self.key:
            return
        self.radiance = self._coarse = None
        self.renderer.textures.drops = drops
        radiance = self._bake(world, snapshot.textures, sampled)
        self.suns, self.radiance = extract_suns(radiance, threshold, count)
        self.key = key
        self.count += 1

    def _bake(self, world, textures, sampled) -> np.ndarray:
        width, height = bake_size(world, textures, sampled)
        renderer = self.renderer
        images = [renderer.textures.get(textures[k]) for k in world.texture_slots]
        shader = renderer.shaders.get(
            ("world_bake", world.graph, len(images)),
            lambda: world_color_info(world.graph, len(images), bake=True),
        )
        target = gpu.types.GPUTexture((width, height), format="RGBA32F")
        fb = gpu.types.GPUFrameBuffer(color_slots=(target,))
        with fb.bind():
            fb.clear(color=(0.0, 0.0, 0.0, 1.0))
            gpu.state.blend_set("NONE")
            gpu.state.viewport_set(0, 0, width, height)
            shader.bind()
            shader.uniform_float("world_viewport", (0.0, 0.0, float(width), float(height)))
            for slot, image in enumerate(images):
                shader.uniform_sampler(f"material_texture_{slot}", image)
            renderer.fullscreen_triangle(shader).draw(shader)
        radiance = read_texture(target, 4)[..., :3].astype(np.float64)
        return np.nan_to_num(radiance, nan=0.0, posinf=0.0, neginf=0.0)
