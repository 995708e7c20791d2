/* The world's light at a surface: the diffuse irradiance E(n) and the split sum's
 * GGX-prefiltered radiance, from the maps the world-light pass bakes (LUCENT_WORLD_MAP:
 * equirectangular, v = 1 straight up, addon/core/world/world_pass.py), or of a constant world
 * (its radiance A in light_block: E = pi A, prefiltered A). Float64 twins:
 * addon/reference/world_light.py. Needs guards.glsl and texture_sampling.glsl. */

/* The roughness levels of the specular atlas (reference/world_light.py WORLD_SPECULAR_LEVELS):
 * level k at roughness k / (levels - 1), level 0 the radiance itself. */
#define WORLD_SPECULAR_LEVELS 6

/* Bilinear over the texel centres of a size-texel equirectangular rectangle at `origin`:
 * u wraps around, v stops at the poles (twin: equirect_bilinear). */
vec4 equirect_rect_linear(sampler2D tex, vec2 uv, ivec2 origin, ivec2 size)
{
  vec2 st = uv * vec2(size) - 0.5;
  vec2 base = floor(st);
  vec2 f = st - base;
  ivec2 x = texel_wrap(vec2(base.x, 0.0), size).x + ivec2(0, 1);
  x.y = (x.y >= size.x) ? 0 : x.y;
  ivec2 y = clamp(ivec2(int(base.y), int(base.y) + 1), ivec2(0), ivec2(size.y - 1));
  vec4 c00 = texelFetch(tex, origin + ivec2(x.x, y.x), 0);
  vec4 c10 = texelFetch(tex, origin + ivec2(x.y, y.x), 0);
  vec4 c01 = texelFetch(tex, origin + ivec2(x.x, y.y), 0);
  vec4 c11 = texelFetch(tex, origin + ivec2(x.y, y.y), 0);
  return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}

/* Level k of an equirectangular mip atlas (mip_chain.py's layout) along d. */
vec3 equirect_level_linear(sampler2D atlas, vec3 d, ivec2 size0, int k)
{
  ivec2 origin = ivec2(0);
  if (k > 0) {
    origin.x = size0.x;
    for (int j = 1; j < k; j++) {
      origin.y += size0.y >> j;
    }
  }
  return equirect_rect_linear(atlas, equirect_uv(d), origin, size0 >> k).rgb;
}

/* Trilinear over an equirectangular mip atlas at level of detail `lod`. */
vec3 equirect_lod_linear(sampler2D atlas, vec3 d, float lod)
{
  ivec2 size0 = mip_base_size(atlas);
  int k = int(floor(lod));
  vec3 c = equirect_level_linear(atlas, d, size0, k);
  float t = lod - float(k);
  return (t > 0.0) ? mix(c, equirect_level_linear(atlas, d, size0, k + 1), t) : c;
}

/* The lobe samples' level-of-detail bias (Krivanek and Colbert 2008 use +1): on the bundled
 * HDRIs at 256 directions a pixel, 0 was noisier (a small bright sun or lamp: 22 % against
 * 14 % on gold under sunrise), +2 blurrier (studio 14 % against 7 %). */
#define WORLD_LOBE_LOD_BIAS 1.0
/* The world's radiance averaged over a GGX lobe's reflected light (F = 1): count directions
 * l of the lobe's visible normals at view V about N (Hammersley points shifted by `shift`),
 * each weighted by G2 / G1 as the lobe's albedo E is, each read from the source's mip level
 * whose texel covers its share of the lobe (filtered importance sampling, Krivanek and
 * Colbert 2008), its share of `total` directions: a pixel's AA samples each take `count`
 * others (their own shift), so the level is the one for all of them and their mean
 * converges to the lobe's, not to a blur of it. The lobe's albedo (Fresnel, energy compensation) comes from the tables: the
 * Principled lobe's light is albedo times this. Where the split sum takes the lobe about the
 * mirror direction with n = v, this is the lobe Cycles integrates, stretched at grazing
 * views. Twin: reference/world_light.py lobe_radiance. */
vec3 world_lobe_radiance_at(
    sampler2D radiance, vec3 N, vec3 V, float alpha, vec2 shift, int count, float total)
{
  vec3 T, B;
  orthonormal_frame(N, T, B);
  vec3 Vl = vec3(dot(V, T), dot(V, B), max(dot(V, N), 1e-4));
  Vl = normalize(Vl);
  float a = max(alpha, 1e-4);
  float a2 = a * a;
  float lambda_v = ggx_lambda(Vl.z, a2);
  ivec2 size0 = mip_base_size(radiance);
  float top = float(mip_level_count(size0) - 1);
  float texel_omega = 2.0 * LUCENT_PI * LUCENT_PI / float(size0.x * size0.y);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int k = 0; k < count; k++) {
    vec2 u = fract(vec2((float(k) + 0.5) / float(count), radical_inverse(uint(k))) + shift);
    vec3 h = ggx_vndf_sample(Vl, a, u);
    vec3 ll = 2.0 * dot(Vl, h) * h - Vl;
    if (ll.z <= 0.0) {
      continue;
    }
    float w = (1.0 + lambda_v) / (1.0 + lambda_v + ggx_lambda(ll.z, a2));
    /* pdf(l) = D(h) G1(v) / (4 cos v) */
    float t = h.z * h.z * (a2 - 1.0) + 1.0;
    float pdf = a2 / (LUCENT_PI * t * t) / (1.0 + lambda_v) / (4.0 * Vl.z);
    vec3 l = ll.x * T + ll.y * B + ll.z * N;
    float sin_theta = max(sqrt(max(1.0 - l.z * l.z, 0.0)), 1e-3);
    float lod = 0.5 * log2(1.0 / (total * pdf) / (texel_omega * sin_theta)) + WORLD_LOBE_LOD_BIAS;
    sum += w * equirect_lod_linear(radiance, l, clamp(lod, 0.0, top));
    weight += w;
  }
  return (weight > 0.0) ? sum / weight : vec3(0.0);
}

#if defined(LUCENT_WORLD_MAP) && defined(GPU_FRAGMENT_SHADER)
/* E(n): the cosine convolution of the world at unit n (W m^-2 per unit radiance scale). */
vec3 world_irradiance(vec3 n)
{
  return equirect_rect_linear(world_irradiance_map, equirect_uv(n), ivec2(0),
                              textureSize(world_irradiance_map, 0)).rgb;
}

#  ifdef LUCENT_WORLD_LOBE_SAMPLES
/* A pixel's and AA sample's shift of the lobe's points (hash.glsl pcg3d): the samples of a
 * pixel differ, so its AA samples average the lobe further. */
vec2 world_sample_shift()
{
  /* The pixel in the whole frame (a tile's or border's origin in sample_info.zw). */
  uvec3 v = pcg3d(
      uvec3(uvec2(gl_FragCoord.xy + frame_block.sample_info.zw), uint(frame_block.sample_info.x)));
  return vec2(v.xy) * 2.3283064365386963e-10;
}

/* The lobe's radiance (world_lobe_radiance_at) from the bake's mip chain. */
#    define WORLD_GLOSSY(N, V, alpha) \
      world_lobe_radiance_at(world_specular, N, V, alpha, world_sample_shift(), \
                             LUCENT_WORLD_LOBE_SAMPLES,                          \
                             float(LUCENT_WORLD_LOBE_SAMPLES) * frame_block.sample_info.y)
#  else
/* The split sum: the prefiltered level at the lobe's roughness about the mirror direction. */
#    define WORLD_GLOSSY(N, V, alpha) world_prefiltered(reflect(-(V), N), sqrt(alpha))
#  endif

/* The world's radiance prefiltered by a GGX lobe of this roughness about unit r: the two
 * levels around it, mixed linearly in roughness. */
vec3 world_prefiltered(vec3 r, float roughness)
{
  ivec2 size0 = mip_base_size(world_specular);
  float x = clamp(roughness, 0.0, 1.0) * float(WORLD_SPECULAR_LEVELS - 1);
  int k = min(int(floor(x)), WORLD_SPECULAR_LEVELS - 2);
  float t = x - float(k);
  return mix(equirect_level_linear(world_specular, r, size0, k),
             equirect_level_linear(world_specular, r, size0, k + 1), t);
}

/* The world's radiance at equirectangular coordinates uv, unfiltered (the bake itself; u
 * wraps, v stops at the poles): the thesis models' environment mapping (environment_bump.glsl). */
vec3 world_radiance_at(vec2 uv)
{
  return equirect_rect_linear(world_specular, uv, ivec2(0), mip_base_size(world_specular)).rgb;
}
#elif defined(LUCENT_WORLD_CONSTANT)
vec3 world_irradiance(vec3 n)
{
  return LUCENT_PI * light_block.ambient_count.rgb;
}

vec3 world_radiance_at(vec2 uv)
{
  return light_block.ambient_count.rgb;
}

#  define WORLD_GLOSSY(N, V, alpha) light_block.ambient_count.rgb
#endif
