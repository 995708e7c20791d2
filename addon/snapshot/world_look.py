"""The material-preview look (issue 9, point 7): the frame lit by one of Blender's bundled
studio HDRIs (datafiles/studiolights/world), turned about Z and scaled, as EEVEE's Material
Preview does, instead of the scene's world, which is left as it is.

The HDRI is the graph an Environment Texture -> Background world would give (so the world
pass bakes, caches and draws it as any other world). Its pixels come from Blender's image
loader: the image is loaded once as a hidden datablock (a name starting with ".", no users,
so never saved with the file) and found again by its path after that."""

from pathlib import Path

import bpy
import numpy as np

from ..core.material_ir import Const, ImageSample, Mapping, TexCoord, VectorMath
from ..core.scene_data import WorldData
from .image_cache import extract_image

STUDIO_HDRIS = ("city", "courtyard", "forest", "interior", "night", "studio", "sunrise", "sunset")
_HIDDEN_PREFIX = ".Lucent look "


def studio_hdri_path(name: str) -> Path:
    return Path(bpy.utils.system_resource("DATAFILES", path="studiolights/world")) / f"{name}.exr"


def _look_image(name: str):
    """The hidden image of bundled HDRI `name`, loaded the first time it is asked for."""
    path = studio_hdri_path(name)
    hidden = _HIDDEN_PREFIX + name
    image = bpy.data.images.get(hidden)
    if image is not None and Path(bpy.path.abspath(image.filepath)) == path:
        return image
    if not path.is_file():
        return None
    image = bpy.data.images.load(str(path), check_existing=False)
    image.name = hidden
    return image


def preload_look(props):
    """The look's image loaded when the setting changes (property_updates.look_chosen)."""
    if props.world_look != "SCENE":
        try:
            _look_image(props.world_look)
        except RuntimeError:
            pass  # a context that may not add data: look_world loads it or warns


def look_world(props, textures, warnings) -> WorldData | None:
    """The look's world (None: the scene's own world, `props.world_look` == "SCENE")."""
    name = props.world_look
    if name == "SCENE":
        return None
    try:
        image = _look_image(name)
    except RuntimeError:  # a context that may not add data (the file could not be loaded)
        image = None
    texture = extract_image(image, warnings) if image is not None else None
    if texture is None:
        warnings.append(f"material preview look: the studio HDRI {name!r} could not be read")
        return None
    textures[texture.key] = texture
    direction = Mapping(
        "POINT",
        TexCoord("GENERATED"),
        Const((0.0, 0.0, 0.0)),
        Const((0.0, 0.0, float(props.world_look_rotation))),
        Const((1.0, 1.0, 1.0)),
    )
    radiance = ImageSample(0, texture.srgb, vector=direction, projection="EQUIRECTANGULAR")
    graph = VectorMath(
        "SCALE", radiance, Const((0.0, 0.0, 0.0)), Const((float(props.world_look_strength),))
    )
    # Its sun taken out as a new world's would be (Blender's defaults of the World > Sun
    # settings): the look lights as that HDRI does as the scene's world.
    defaults = bpy.types.World.bl_rna.properties
    return WorldData(
        color=np.zeros(3),
        graph=graph,
        texture_slots=(texture.key,),
        camera_visible=bool(props.world_look_background),
        background_blur=float(props.world_look_blur),
        sun_threshold=_default(defaults, "sun_threshold", 0.0),
        sun_angle=_default(defaults, "sun_angle", 0.0),
        sun_shadow=bool(_default(defaults, "use_sun_shadow", True)),
    )


def _default(properties, name, fallback):
    prop = properties.get(name)
    return prop.default if prop is not None else fallback
