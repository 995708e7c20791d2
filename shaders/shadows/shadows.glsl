/* Shadow-map lookups (thesis 7.2.3) with bias and filtering; needs guards.glsl,
 * shadow_math.glsl, the shadow
 * block and the `shadow_atlas` sampler (an R32F array of linear distances, see
 * addon/core/shadows/map_plan.py). One filter is compiled in: LUCENT_SHADOW_FILTER_NONE, _PCF
 * (a (2r+1)^2 texel box, Reeves et al. 1987), _POISSON (16 Poisson-disc taps) or _PCSS
 * (Fernando 2005: blocker search, penumbra from the light's size, then a disc of taps). */

#define LUCENT_SHADOW_CLEAR 1e30 /* what an empty layer holds: no caster, lit */
/* PCSS kernels are capped (texels): their taps are a fixed count, so the cap bounds the reach
 * (and the texture cache's misses), not the work. 24 hardened every penumbra wider than 24
 * texels (a 0.6 m light's over a 1 m gap: 140 texels at 2048); 512 covers a map's quarter. */
#define LUCENT_SHADOW_MAX_KERNEL 512.0

const vec2 poisson_disc[16] = vec2[16](vec2(-0.94201624, -0.39906216),
                                       vec2(0.94558609, -0.76890725),
                                       vec2(-0.09418410, -0.92938870),
                                       vec2(0.34495938, 0.29387760),
                                       vec2(-0.91588581, 0.45771432),
                                       vec2(-0.81544232, -0.87912464),
                                       vec2(-0.38277543, 0.27676845),
                                       vec2(0.97484398, 0.75648379),
                                       vec2(0.44323325, -0.97511554),
                                       vec2(0.53742981, -0.47373420),
                                       vec2(-0.26496911, -0.41893023),
                                       vec2(0.79197514, 0.19090188),
                                       vec2(-0.24188840, 0.99706507),
                                       vec2(-0.81409955, 0.91437590),
                                       vec2(0.19984126, 0.78641367),
                                       vec2(0.14383161, -0.14100790));

/* A light's shadow is its tiles (light_shadow_layers: x the first, y the count; one a cube
 * face or a sun's cascade) and its projections (w the first map): a spot, an area light and
 * each cascade one map with its matrix, a cube one map for its six faces, which are projected
 * by the faces' axes (cube_right, cube_up, cube_forward) instead of a matrix each. A map's
 * origin.w: 0 orthographic, 1 perspective, 2 a cube. */
#define LUCENT_SHADOW_CUBE 1.5

int shadow_map_index(int light, int layer)
{
  vec4 layers = light_shadow_layers(light);
  int first_map = int(layers.w);
  bool cube = shadow_block.map_origin[first_map].w > LUCENT_SHADOW_CUBE;
  return cube ? first_map : first_map + layer - int(layers.x);
}

float shadow_distance(int map, vec3 P)
{
  vec4 origin = shadow_block.map_origin[map];
  vec3 d = P - origin.xyz;
  return (origin.w > 0.5) ? length(d) : dot(d, shadow_block.map_axis[map].xyz);
}

/* World size of one texel of `layer` at the receiver (perspective maps grow with distance):
 * a cube face's 90 degrees over its tile's texels, else the map's own scale. */
float shadow_texel(int map, vec4 tile, float distance)
{
  float w = shadow_block.map_origin[map].w;
  float scale = (w > LUCENT_SHADOW_CUBE) ? 2.0 / tile.z :
                                           shadow_block.map_axis[map].w;
  return (w > 0.5) ? scale * distance : scale;
}

/* The tile that sees P: a point light's cube face by the major axis of P - light. */
int shadow_layer(int light, vec3 P)
{
  vec4 layers = light_shadow_layers(light);
  int first = int(layers.x);
  int count = int(layers.y);
  if (first < 0 || count == 1) {
    return first;
  }
  vec4 origin = shadow_block.map_origin[int(layers.w)];
  if (origin.w > LUCENT_SHADOW_CUBE) {
    return first + cube_face(P - origin.xyz);
  }
  /* A sun's cascades: the first whose far depth is beyond P's view depth. */
  float depth = -(frame_block.view_matrix * vec4(P, 1.0)).z;
  vec4 far = light_cascade_far(light);
  int cascade = int(depth > far.x) + int(depth > far.y) + int(depth > far.z);
  return first + min(cascade, count - 1);
}

/* The map's depth at `texel` of a tile of the atlas (`tile`: layer_tile's first texel, size
 * and page, core/shadows/atlas_tiles.py), clamped to the tile as to a map of its own. The
 * tile is read from the block once a lookup and passed down: read per tap, at a layer that
 * differs from pixel to pixel (a cube's faces), it doubled llvmpipe's shadow lookups. */
float shadow_depth_at(vec2 texel, vec4 tile)
{
  ivec2 t = clamp(ivec2(floor(texel)), ivec2(0), ivec2(int(tile.z) - 1));
  return texelFetch(shadow_atlas, ivec3(t + ivec2(tile.xy), int(tile.w)), 0).r;
}

float shadow_compare(vec2 texel, vec4 tile, float receiver)
{
  return (shadow_depth_at(texel, tile) < receiver) ? 0.0 : 1.0;
}

/* A rotation of the disc per map texel (a hash of its position), so neighbouring texels use
 * different taps: 16 fixed taps alone quantise a penumbra into 17 repeating bands (measured in
 * docs/SHADOWS.md); rotated, the banding becomes fine noise. Each AA sample turns it further
 * by the golden ratio of a turn, so a pixel's samples average different taps, not one set
 * eight times (its static noise was most of PCSS's error in a penumbra). */
#ifndef LUCENT_SHADOW_TURN
/* The AA sample whose turn it is; the pixel-centre visibility pass (shadow_visibility_frag.glsl)
 * turns it through several in one lookup instead. */
#  define LUCENT_SHADOW_TURN frame_block.sample_info.x
#endif
mat2 shadow_disc_rotation(vec2 texel)
{
  float turn = fract(52.9829189 * fract(dot(floor(texel), vec2(0.06711056, 0.00583715))) +
                     0.61803398875 * LUCENT_SHADOW_TURN);
  float angle = 6.28318530718 * turn;
  float c = cos(angle), s = sin(angle);
  return mat2(c, s, -s, c);
}

/* PCSS's taps: 16 on Vogel's spiral, r = sqrt((k + 1/2) / 16) at k golden angles
 * (2.39996...), uniform over the unit disc as a light's disc is. PCSS's filter is the light's
 * footprint through the blocker plane, so its taps must cover a disc evenly: the classic 16
 * Poisson taps fill [-1, 1]^2 (rms radius 0.92 against the disc's 0.71) and widened every
 * penumbra by 30 %. 16 to search and 16 to filter: 8 + 8 took a 960 x 540 frame from 0.98 to
 * 0.62 s but the error from 11.1 / 11.7 % to 12.1 / 14.0 % (docs/SHADOWS.md). */
#define LUCENT_SHADOW_DISC_TAPS 16
const vec2 vogel_disc[16] = vec2[16](vec2(0.17677670, 0.00000000),
                                     vec2(-0.22577219, 0.20682582),
                                     vec2(0.03455805, -0.39377118),
                                     vec2(0.28457122, 0.37117276),
                                     vec2(-0.52222319, -0.09237393),
                                     vec2(0.49469539, -0.31468471),
                                     vec2(-0.16546593, 0.61552500),
                                     vec2(-0.31556147, -0.60759440),
                                     vec2(0.68464216, 0.25003022),
                                     vec2(-0.71225609, 0.29400896),
                                     vec2(0.34335450, -0.73372862),
                                     vec2(0.25373024, 0.80893199),
                                     vec2(-0.76474589, -0.44318588),
                                     vec2(0.89713398, -0.19723239),
                                     vec2(-0.54750690, 0.77877223),
                                     vec2(-0.12648677, -0.97608970));

/* The fraction of 16 taps over a disc of `radius` texels, turned per texel and AA sample,
 * that see past the receiver: PCSS's (`vogel`: the uniform disc), each biased by its distance
 * times `slope` (the receiver's depth change per texel, texel * tan(theta), shadow_math.glsl
 * shadow_tan_theta), or the POISSON filter's classic set with `slope` 0. */
float shadow_disc_filter(vec2 texel, vec4 tile, float receiver, float radius, float slope, bool vogel)
{
  mat2 rotation = shadow_disc_rotation(texel);
  float lit = 0.0;
  for (int k = 0; k < LUCENT_SHADOW_DISC_TAPS; k++) {
    vec2 offset = rotation * (vogel ? vogel_disc[k] : poisson_disc[k]) * radius;
    lit += shadow_compare(texel + offset, tile, receiver - length(offset) * slope);
  }
  return lit / float(LUCENT_SHADOW_DISC_TAPS);
}

/* What the blocker search returns where no tap lies before the receiver. Not 0: a sun's
 * orthographic depths are measured from its map's plane and may be negative. */
#define LUCENT_SHADOW_NO_BLOCKER -1e30

/* PCSS's blocker search: the farthest depth among 16 taps over a disc of `radius` texels
 * (Vogel's, turned by `rotation`) that lie before the receiver, each biased by its distance
 * times `slope`; LUCENT_SHADOW_NO_BLOCKER where none does. */
float shadow_farthest_blocker(
    vec2 texel, vec4 tile, float receiver, float radius, float slope, mat2 rotation)
{
  float farthest = LUCENT_SHADOW_NO_BLOCKER;
  for (int k = 0; k < LUCENT_SHADOW_DISC_TAPS; k++) {
    vec2 offset = rotation * vogel_disc[k] * radius;
    float d = shadow_depth_at(texel + offset, tile);
    if (d < receiver - length(offset) * slope) {
      farthest = max(farthest, d);
    }
  }
  return farthest;
}

float shadow_filter(vec2 texel,
                    vec4 tile,
                    float receiver,
                    float texel_world,
                    float light_radius,
                    float tan_theta,
                    bool perspective)
{
#if defined(LUCENT_SHADOW_FILTER_PCF)
  /* The kernel radius is a compile-time constant, so the loops unroll. */
  const int r = LUCENT_SHADOW_PCF_RADIUS;
  float lit = 0.0;
  for (int j = -r; j <= r; j++) {
    for (int i = -r; i <= r; i++) {
      lit += shadow_compare(texel + vec2(i, j), tile, receiver);
    }
  }
  return lit / float((2 * r + 1) * (2 * r + 1));
#elif defined(LUCENT_SHADOW_FILTER_POISSON)
  return shadow_disc_filter(texel, tile, receiver, shadow_block.filter_params.x, 0.0, false);
#elif defined(LUCENT_SHADOW_FILTER_PCSS)
  float slope = texel_world * tan_theta;
  if (light_radius <= 0.0) {
    /* A light of no size: hard shadows, their edges filtered over a texel's disc. */
    return shadow_disc_filter(texel, tile, receiver, 1.0, slope, true);
  }
  /* Blocker search over the light's footprint, in texels at the receiver. */
  mat2 rotation = shadow_disc_rotation(texel);
  float search = min(light_radius / texel_world, LUCENT_SHADOW_MAX_KERNEL);
  /* The farthest blocker, not their mean (Fernando's): a curved blocker's silhouette, which
   * casts the edge, is its farthest point the search sees; the mean of a sphere's front
   * widened its penumbra 1.8-fold (measured: 14.6 % against 11.1 %, docs/SHADOWS.md). */
  float blocker = shadow_farthest_blocker(texel, tile, receiver, search, slope, rotation);
  if (blocker == LUCENT_SHADOW_NO_BLOCKER) {
    return 1.0;
  }
  /* That search spans the light's footprint at half the receiver's distance, wider than the
   * light's cone from the receiver at a nearer blocker, so it finds blockers that cast
   * nothing here. Searched again over the cone's footprint at that blocker (the penumbra's
   * disc): the area light's error in the shadowed region 11.7 -> 7.9 %, the sized point
   * light's 11.1 -> 10.9 % (docs/SHADOWS.md "Soft shadows"). */
  float cone = clamp(pcss_penumbra(receiver, blocker, light_radius, perspective) / texel_world,
                     0.5,
                     LUCENT_SHADOW_MAX_KERNEL);
  float refined = shadow_farthest_blocker(texel, tile, receiver, cone, slope, rotation);
  blocker = (refined == LUCENT_SHADOW_NO_BLOCKER) ? blocker : refined;
  float penumbra = pcss_penumbra(receiver, blocker, light_radius, perspective);
  return shadow_disc_filter(texel,
                            tile,
                            receiver,
                            clamp(penumbra / texel_world, 0.5, LUCENT_SHADOW_MAX_KERNEL),
                            slope,
                            true);
#else
  return shadow_compare(texel, tile, receiver);
#endif
}

/* Fraction of light `light` reaching P (1 lit, 0 shadowed). N is the shading normal, L the
 * direction to the light. Bias (in texels at the receiver, params of the shadow block):
 * normal offset, scaled by sin(theta) so it vanishes facing the light, then constant plus
 * slope-scaled tan(theta). */
float light_shadow(int light, vec3 P, vec3 N, vec3 L)
{
  int layer = shadow_layer(light, P);
  if (layer < 0) {
    return 1.0;
  }
  vec4 tile = shadow_block.layer_tile[layer];
  if (tile.z < 0.5) {
    return 1.0; /* a face or cascade that sees no caster */
  }
  int map = shadow_map_index(light, layer);
  vec4 origin = shadow_block.map_origin[map];
  float texel = shadow_texel(map, tile, shadow_distance(map, P));
  vec3 Po = shadow_offset_point(P, N, L, texel, shadow_block.bias.z);
  vec4 clip;
  if (origin.w > LUCENT_SHADOW_CUBE) {
    /* The face's view and 90-degree projection: x, y along its right and up, w along it. */
    int face = layer - int(light_shadow_layers(light).x);
    vec3 d = Po - origin.xyz;
    clip = vec4(dot(shadow_block.cube_right[face].xyz, d),
                dot(shadow_block.cube_up[face].xyz, d),
                0.0,
                dot(shadow_block.cube_forward[face].xyz, d));
  }
  else {
    clip = shadow_block.map_matrix[map] * vec4(Po, 1.0);
  }
  if (clip.w <= 0.0) {
    return 1.0;
  }
  vec2 ndc = clip.xy / clip.w;
  if (any(greaterThan(abs(ndc), vec2(1.0)))) {
    return 1.0; /* outside the map: nothing was rendered there, so no caster */
  }
  float receiver = shadow_distance(map, Po) -
                   shadow_depth_bias(N, L, texel, shadow_block.bias.x, shadow_block.bias.y);
  vec2 texel_pos = (ndc * 0.5 + 0.5) * tile.z;
  return shadow_filter(texel_pos,
                       tile,
                       receiver,
                       texel,
                       light_shadow_layers(light).z,
                       shadow_tan_theta(N, L),
                       origin.w > 0.5);
}
