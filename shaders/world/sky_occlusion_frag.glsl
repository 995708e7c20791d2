/* The world light's visibility at each pixel from the sky maps (core/world/sky_plan.py): at
 * the pixel's world point, each direction's map says whether the sky is seen along it (2 x 2
 * texels, bilinear), and the directions are weighed by sky_direction_weight. Needs
 * guards.glsl, occlusion.glsl and depth_geometry.glsl. In: scene_depth, inverse_projection,
 * occlusion_params (y: 1 orthographic), sky (SkyBlock), sky_atlas (one layer a direction). */

/* The lit fraction of direction k's map at world point P (normal N, cosine cos_l to the sky
 * direction): the point moved LUCENT_SKY_NORMAL_OFFSET texels off the surface, compared with
 * the nearest caster's distance along the light, LUCENT_SKY_BIAS texels plus the slope's
 * rise across a texel (tan, at most LUCENT_SKY_SLOPE_MAX) of slack. */
float sky_map_lit(int k, vec3 P, vec3 N, float cos_l)
{
  float texel = sky.axis[k].w;
  vec3 p = P + N * (LUCENT_SKY_NORMAL_OFFSET * texel);
  vec4 clip = sky.view_projection[k] * vec4(p, 1.0);
  vec2 uv = clip.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) {
    return 1.0; /* outside every caster's bounds */
  }
  float sin_l = sqrt(max(1.0 - cos_l * cos_l, 0.0));
  float tan_l = (sin_l < LUCENT_SKY_SLOPE_MAX * cos_l) ? sin_l / cos_l : LUCENT_SKY_SLOPE_MAX;
  float slack = texel * (LUCENT_SKY_BIAS + tan_l);
  float along = dot(p, sky.axis[k].xyz) - slack;
  ivec2 size = textureSize(sky_atlas, 0).xy;
  vec2 st = uv * vec2(size) - 0.5;
  ivec2 base = ivec2(floor(st));
  vec2 f = st - floor(st);
  float lit[4];
  for (int c = 0; c < 4; c++) {
    ivec2 q = clamp(base + ivec2(c & 1, c >> 1), ivec2(0), size - 1);
    lit[c] = (along <= texelFetch(sky_atlas, ivec3(q, k), 0).r) ? 1.0 : 0.0;
  }
  return mix(mix(lit[0], lit[1], f.x), mix(lit[2], lit[3], f.x), f.y);
}

void main()
{
  ivec2 size = textureSize(scene_depth, 0);
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 P_view, V;
  if (!occlusion_surface(pixel, size, P_view, V)) {
    out_occlusion = 1.0; /* no surface: nothing to occlude */
    return;
  }
  vec3 N_view = occlusion_view_normal(pixel, size, P_view, V);
  vec3 P = (sky.view_to_world * vec4(P_view, 1.0)).xyz;
  vec3 N = safe_normalize(mat3(sky.view_to_world) * N_view);
  float seen = 0.0, total = 0.0;
  for (int k = 0; k < LUCENT_SKY_DIRECTIONS; k++) {
    vec3 towards_sky = sky.direction[k].xyz;
    float w = sky_direction_weight(N, towards_sky, sky.direction[k].w);
    if (w > 0.0) {
      seen += w * sky_map_lit(k, P, N, dot(N, towards_sky));
      total += w;
    }
  }
  out_occlusion = (total > 0.0) ? clamp(seen / total, 0.0, 1.0) : 1.0;
}
