"""Transparent casters, shared by the shadow-map and planar-shadow passes: which alpha graph a
caster's material slot casts with, the create-info parts that evaluate it, and its textures.

Cycles lets 1 - alpha of the light through a Principled Alpha (a transparent closure), so a
caster keeps a fraction alpha of its fragments: by an ordered dither in a shadow map
(shadows/shadow_alpha.glsl: the filter averages neighbouring texels), by the surfaces' hashed
alpha in a planar mask (common/alpha_hash.glsl: the AA samples average it).
"""

from ..material_ir import images, uses_geometry, uses_vertex_data
from ..surface.material_codegen import fragment_function, texture_sampler
from ..variant import GRAPH_LIBRARY


def caster_alpha(snapshot, instance, slot):
    """The alpha graph slot `slot` of `instance` casts its shadow with, and the texture keys
    its image slots name (None, (): an opaque caster)."""
    key = instance.materials[slot] if slot < len(instance.materials) else None
    material = snapshot.materials.get(key)
    if material is None or material.alpha_graph is None or not material.transparent_shadow:
        return None, ()
    graph = material.alpha_graph
    if uses_geometry(graph) or uses_vertex_data(graph):
        return None, ()  # the caster shaders have no normal, view or vertex data: opaque
    return material.alpha_graph, material.texture_slots


def add_alpha_inputs(info, iface, alpha_graph, keep_library) -> tuple:
    """Declare what `alpha_graph` reads (the uv, its images, the object's seed) on a caster
    create-info; (library files, generated GLSL) for its fragment stage, `keep_library` the
    file that decides which fragments stay."""
    iface.smooth("VEC2", "v_uv")
    info.define("LUCENT_CASTER_ALPHA", "1")
    info.define("MIP_LOD_BIAS", "0.0")  # no texture LOD bias for the casters
    info.vertex_in(1, "VEC2", "uv")
    info.push_constant("INT", "alpha_seed")
    for slot in range(max((i.slot for i in images(alpha_graph)), default=-1) + 1):
        info.sampler(slot, "FLOAT_2D", texture_sampler(slot))
    library = [*GRAPH_LIBRARY, keep_library]
    return library, fragment_function("float", "material_alpha", alpha_graph)


def caster_textures(renderer, snapshot, slots) -> tuple:
    return tuple(renderer.textures.get(snapshot.textures[key]) for key in slots)


def bind_caster_alpha(shader, seed, textures):
    """The seed (the caster's instance index) and images of a transparent caster's draw."""
    shader.uniform_int("alpha_seed", seed)
    for k, texture in enumerate(textures):
        shader.uniform_sampler(texture_sampler(k), texture)
