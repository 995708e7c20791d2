"""Every fixed limit of the renderer, in one place. The uniform blocks (blocks.py), the GLSL
unrolled per slot (variant.py) and the planning rules all read these names, so raising one
changes every place that depends on it; test_limits.py checks what the GPU allows."""

# Lights in the LightBlock arrays: frames with up to this many read them from the uniform
# block, every light at every pixel (exact). More go to the light table (a texture read by
# texelFetch, core/light_table.py) with a reach each and a grid that culls them.
UNIFORM_LIGHTS_MAX = 64
# Lights in one frame's light table; past them a warning and the first ones only.
MAX_LIGHTS = 16384
# A light's texels in the table: the LightBlock's seven members, then its shadow's light layers
# and cascade depths (the ShadowBlock's two per-light members).
LIGHT_RECORD_TEXELS = 9
# Texels per row of the light table (its records, then the grid's cells and light lists).
LIGHT_TABLE_WIDTH = 1024
# Cells the light grid aims at (core/light_grid.py): its cells' lists and headers stay a few
# MiB at 4096 lights.
LIGHT_GRID_CELLS = 8192
# Cells of the far field of what the light threshold culls (core/light_far_field.py): it is
# smooth, so coarser than the lists' grid (a (cells, lights) sum: 16 M pairs and 0.4 s at 4096
# lights here; 1024 cells: 2.8 % from every light on the many-lights test floor, 4096: 1.4 %).
FAR_FIELD_CELLS = 4096
# The light grid's list entries at most (four a texel, so 64 MiB; float32 holds every index up
# to 2^24 exactly); past them the frame reads every light where it reaches (a warning).
LIGHT_GRID_ENTRIES_MAX = 2**24
# Frames with at most this many lights get a surface shader with the light loop unrolled and
# each light's kind a constant (llvmpipe has no real branching: a loop runs every kind).
STATIC_LIGHTS_MAX = 16
# Lights whose Blinn-Phong half vector can be interpolated from the vertices (one varying each,
# thesis 6.6.2); further lights use the exact per-pixel H.
VERTEX_HALF_MAX = 4

# Shadow projections a frame (the ShadowBlock's per-map matrix, origin and axis): a spot, an
# area light or a sun cascade takes one, a point light's cube one for its six faces.
MAX_SHADOW_MAPS = 64
# Shadow tiles a frame (the ShadowBlock's per-tile vec4: 480 keep the block within the
# portable 16 KiB): a spot, an area light or a cascade takes one, a point light six (a face
# that sees no caster takes its entry but no texels): 64 shadowed point lights fit.
MAX_SHADOW_TILES = 480
# Pages (layers) of the shadow atlas, one R32F array texture of Shadow Map Size squared each;
# the maps are tiles packed into them (shadows/atlas_tiles.py), halved to fit past this.
MAX_SHADOW_PAGES = 48
# Sun cascades per light (ShadowBlock.cascade_far holds one vec4 of far depths per light).
MAX_CASCADES = 4
# Directions of the world occlusion's sky maps (SkyBlock arrays; core/world/sky_plan.py).
SKY_DIRECTIONS = 64
# Lights shadowed through screen-space masks (shadow volumes, planar shadows): one sampler each.
MASK_LIGHTS_MAX = 4

# View-cosine nodes of the Principled BSDF's lookup rows in the MaterialBlock (Cycles' ggx_E
# has 32; its 16-node tables use the first 16).
PRINCIPLED_LUT_NODES = 32

# Instances of one mesh and material drawn by one instanced draw: their matrices in one
# InstanceBlock (a mat4 and three vec4 each, 14 KiB: within the portable 16 KiB of a block).
INSTANCES_PER_DRAW = 128

# AA samples summed by one accumulate pass: one sampler each.
ACCUMULATE_BATCH = 8
# Occlusion culling's occluders a frame (occlusion_culling.py): the nearest big opaque draws,
# drawn once per AA sample into the Hi-Z level.
OCCLUDERS_MAX = 32
# Colour attachments of a framebuffer in Blender's Python gpu module (GPUFrameBuffer raises
# "too many attachments, max is 6" past it): bounds what one draw writes beside its colour.
FRAMEBUFFER_COLORS_MAX = 6

# The sampler units of the surface shader: material images, normal map, shadow atlas, masks.
# UV maps a material's graphs may name besides the mesh's render (or first named) one: each is
# a vertex attribute and a varying (uv_1, ...).
EXTRA_UV_MAPS_MAX = 2
# Images a material's colour graphs read (units 0 .. MATERIAL_TEXTURES_MAX - 1).
MATERIAL_TEXTURES_MAX = 4
SURFACE_SAMPLER_NORMAL_MAP = MATERIAL_TEXTURES_MAX
SURFACE_SAMPLER_SHADOW_ATLAS = MATERIAL_TEXTURES_MAX + 1
SURFACE_SAMPLER_FIRST_MASK = MATERIAL_TEXTURES_MAX + 2
# A frame past UNIFORM_LIGHTS_MAX lights reads its light table through the last mask unit, so
# such a frame has one screen mask fewer (core/light_table.py mask_slots).
SURFACE_SAMPLER_LIGHT_TABLE = SURFACE_SAMPLER_FIRST_MASK + MASK_LIGHTS_MAX - 1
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

# The farthest the world occlusion's GTAO search reaches on screen (pixels): a tile of a frame
# drawn in tiles is drawn with this much of its neighbours around it (and two pixels more, for
# the depth normal's neighbours), so its occlusion is the whole frame's.
AO_MAX_PIXELS = 256
TILE_MARGIN_OCCLUSION = AO_MAX_PIXELS + 2
# The widest or tallest a frame is drawn in one piece by default (scene.lucent.tile_size; the
# GPU's texture limit where that is smaller); past it the frame is drawn in tiles
# (core/tiles.py). A frame's targets take about 150 bytes a pixel at 8 AA samples (8 sample
# colours and the accumulation in RGBA32F, depth), so a 4096 x 4096 tile holds about 2.4 GiB
# of GPU memory, an 8192 one four times that.
TILE_SIZE_DEFAULT = 4096
