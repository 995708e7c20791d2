"""Every fixed limit of the renderer, in one place. The uniform blocks (blocks.py), the GLSL
unrolled per slot (variant.py) and the planning rules all read these names, so raising one
changes every place that depends on it; test_limits.py checks what the GPU allows."""

# Lights in the LightBlock arrays (one frame).
MAX_LIGHTS = 64
# Frames with at most this many lights get a surface shader with the light loop unrolled and
# each light's kind a constant (llvmpipe has no real branching: a loop runs every kind).
STATIC_LIGHTS_MAX = 16
# Lights whose Blinn-Phong half vector can be interpolated from the vertices (one varying each,
# thesis 6.6.2); further lights use the exact per-pixel H.
VERTEX_HALF_MAX = 4

# Layers of the shadow atlas (one R32F array texture): a spot or a sun cascade takes one,
# a point light six.
MAX_SHADOW_LAYERS = 48
# Sun cascades per light (ShadowBlock.cascade_far holds one vec4 of far depths per light).
MAX_CASCADES = 4
# Directions of the world occlusion's sky maps (SkyBlock arrays; core/world/sky_plan.py).
SKY_DIRECTIONS = 64
# Lights shadowed through screen-space masks (shadow volumes, planar shadows): one sampler each.
MASK_LIGHTS_MAX = 4

# View-cosine nodes of the Principled BSDF's lookup rows in the MaterialBlock (Cycles' ggx_E
# has 32; its 16-node tables use the first 16).
PRINCIPLED_LUT_NODES = 32

# AA samples summed by one accumulate pass: one sampler each.
ACCUMULATE_BATCH = 8

# The sampler units of the surface shader: material images, normal map, shadow atlas, masks.
# UV maps a material's graphs may name besides the mesh's render (or first named) one: each is
# a vertex attribute and a varying (uv_1, ...).
EXTRA_UV_MAPS_MAX = 2
# Images a material's colour graphs read (units 0 .. MATERIAL_TEXTURES_MAX - 1).
MATERIAL_TEXTURES_MAX = 4
SURFACE_SAMPLER_NORMAL_MAP = MATERIAL_TEXTURES_MAX
SURFACE_SAMPLER_SHADOW_ATLAS = MATERIAL_TEXTURES_MAX + 1
SURFACE_SAMPLER_FIRST_MASK = MATERIAL_TEXTURES_MAX + 2
# Cycles' GGX tables, for a Principled roughness from a node graph (after the masks).
SURFACE_SAMPLER_GGX_E = SURFACE_SAMPLER_FIRST_MASK + MASK_LIGHTS_MAX
SURFACE_SAMPLER_S_IOR = SURFACE_SAMPLER_GGX_E + 1
# A Principled coat's own Normal Map image.
SURFACE_SAMPLER_COAT_NORMAL_MAP = SURFACE_SAMPLER_S_IOR + 1
# The world's light: its irradiance map, its specular atlas, the metal lobe's albedo table.
SURFACE_SAMPLER_WORLD_IRRADIANCE = SURFACE_SAMPLER_COAT_NORMAL_MAP + 1
SURFACE_SAMPLER_WORLD_SPECULAR = SURFACE_SAMPLER_WORLD_IRRADIANCE + 1
SURFACE_SAMPLER_METAL_ALBEDO = SURFACE_SAMPLER_WORLD_SPECULAR + 1
# The GL minimum of fragment texture units; every shader must stay within it.
MIN_FRAGMENT_SAMPLERS = 16

# Mip level of detail per AA sample: lod + this * log2(samples). The samples of a pixel also
# average the texels under it, so each could read a footprint sqrt(samples) smaller (-0.5).
# Measured on the test_mipmaps.py scene (mean error against Cycles at 4 / 8 / 16 / 64 AA
# samples): 0 -> 6.0 / 4.8 / 4.8 / 2.9 %, -0.25 -> 6.6 / 5.5 / 4.7 / 1.8 %, -0.5 -> 7.7 / - /
# 5.1 / 1.7 %, no mipmaps 12.5 / 9.2 / 6.2 / 1.8 %: no bias is as good on average and the
# plain OpenGL rule.
MIP_LOD_BIAS_PER_SAMPLES = 0.0

# The world's bake where the glossy lobes sample it: the world's images' own resolution (a
# coat's near-mirror lobe reads it: on the night HDRI's coated sphere 21 % at 512 x 256
# against 4.2 % at its 1024 x 512, scripts/world_report.py), at most this wide (32 MiB of
# RGBA32F at 2048 x 1024, 48 with its mip chain).
SAMPLED_BAKE_MAX_WIDTH = 2048
