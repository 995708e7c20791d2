/* A material's lighting summed over the frame's lights: material_diffuse, material_specular,
 * material_tangent_frame and screen_mask_factor come before this file, generated for the
 * variant from addon/core/models.py (addon/core/variant.py), so a shader holds only the models
 * its material uses (thesis 6.5/6.6). Used by the vertex stage (flat, Gouraud, hybrid) and the
 * fragment stage (per pixel, hybrid). Needs guards, lights, diffuse, specular (when a specular
 * model is set), the light, frame and material blocks. */

/* Direction to the eye: towards the camera, or against the view axis for orthographic. */
vec3 view_direction(vec3 P)
{
  return (frame_block.camera_position.w > 0.5) ?
             safe_normalize(frame_block.camera_position.xyz - P) :
             -frame_block.camera_forward.xyz;
}

/* Where the loop reads each light's kind at run time, the kinds the frame lacks are compiled
 * out (LUCENT_LIGHTS_SPOT, LUCENT_LIGHTS_AREA from variant.py): llvmpipe runs both sides of a
 * branch, so 64 point lights paid for the area lights' integral (measured 15.5 s against
 * 0.7 s for 16 unrolled ones, scripts/light_scaling.py). Unrolled, each kind is a constant. */
#if defined(LUCENT_STATIC_LIGHTS) || defined(LUCENT_LIGHTS_SPOT)
#  define LIGHT_IS_SPOT(kind) ((kind) == LIGHT_SPOT)
#else
#  define LIGHT_IS_SPOT(kind) false
#endif
#if defined(LUCENT_STATIC_LIGHTS) || defined(LUCENT_LIGHTS_AREA)
#  define LIGHT_IS_AREA(kind) ((kind) == LIGHT_AREA)
#else
#  define LIGHT_IS_AREA(kind) false
#endif

#if defined(LUCENT_PARALLAX) && defined(GPU_FRAGMENT_SHADER)
/* surface/parallax.glsl: a parallax-mapped relief's own shadow, a light's angular size */
float parallax_shadow(vec3 L, float spread);
float parallax_light_spread(int i, vec3 P);
#endif
/* Emboss bump mapping (surface/parallax.glsl, thesis 7.1.1) scales each light's diffuse. */
#if defined(LUCENT_PARALLAX_EMBOSS) && defined(GPU_FRAGMENT_SHADER)
float parallax_emboss(vec3 L);
#  define LIGHT_EMBOSS(L) parallax_emboss(L)
#else
#  define LIGHT_EMBOSS(L) 1.0
#endif

/* Fraction of light i reaching P: shadows.glsl's lookup where the frame has shadow maps, times
 * the screen-space masks of shadow volumes and planar shadows (generated per variant), times
 * a parallax-mapped relief's own shadow. */
float shadow_factor(int i, vec3 P, vec3 N, vec3 L)
{
  float lit = 1.0;
#ifdef LUCENT_SHADOWS
  lit = light_shadow(i, P, N, L);
#elif defined(LUCENT_SHADOW_ONCE) && defined(GPU_FRAGMENT_SHADER)
  /* Looked up once at the pixel's centre (core/shadows/visibility_plan.py): a slot a
   * shadowed light, four a layer, one a channel; shadow_slot_of(i) is generated. */
  int slot = shadow_slot_of(i);
  if (slot >= 0) {
    lit = texelFetch(shadow_visibility, ivec3(ivec2(gl_FragCoord.xy), slot / 4), 0)[slot % 4];
  }
#endif
  lit *= screen_mask_factor(i);
#if defined(LUCENT_PARALLAX) && defined(GPU_FRAGMENT_SHADER)
  lit *= parallax_shadow(L, parallax_light_spread(i, P));
#endif
  return lit;
}

#ifdef LUCENT_PASS_SHADOW
/* The Shadow pass's sums over the lights (surface_frag.glsl write_material_passes): the
 * diffuse light with the lights' shadows, and without. */
vec3 shadow_pass_lit = vec3(0.0);
vec3 shadow_pass_unshadowed = vec3(0.0);
#  define SHADOW_PASS_ADD(unshadowed, lit) \
    { \
      vec3 unshadowed_light = (unshadowed); \
      shadow_pass_unshadowed += unshadowed_light; \
      shadow_pass_lit += unshadowed_light * (lit); \
    }
#else
#  define SHADOW_PASS_ADD(unshadowed, lit)
#endif

#ifdef LUCENT_LIGHT_GROUPS
/* The light groups drawn beside the colour (addon/core/light_groups.py): each group's lights'
 * diffuse and glossy light, summed apart as `sum_lights` sums every light's, for
 * surface_frag.glsl to shade each group's pass as it shades the colour. light_group_of(i) is
 * generated (LightGroupOutputs.glsl): a constant where the light list is unrolled. */
vec3 group_diffuse[LUCENT_LIGHT_GROUPS];
vec3 group_specular[LUCENT_LIGHT_GROUPS];
#  define LIGHT_GROUP_ADD(i, diffuse, specular) \
    { \
      int light_group = light_group_of(i); \
      for (int k = 0; k < LUCENT_LIGHT_GROUPS; k++) { \
        if (k == light_group) { \
          group_diffuse[k] += (diffuse); \
          group_specular[k] += (specular); \
        } \
      } \
    }
#  ifdef LUCENT_LIGHT_TABLE
#    error "the light table's far field sums every group's lights (light_groups.in_pass_groups)"
#  endif
#else
#  define LIGHT_GROUP_ADD(i, diffuse, specular)
#endif

struct LightSum {
  vec3 diffuse;  /* sum of material_diffuse * irradiance */
  vec3 specular; /* sum of material_specular * irradiance */
};

/* A Mix or Add Shader of two BSDFs: both closure stacks' lobes, weighed (mixed_closure.py). */
#ifdef LUCENT_MIX_SHADER
#  define principled_lobes(N, L, V) \
    (mix_weight_a * principled_specular(N, L, V) + mix_weight_b * principled_b_specular(N, L, V))
#else
#  define principled_lobes(N, L, V) principled_specular(N, L, V)
#endif

/* What a light adds: the models' diffuse and specular per unit albedo and weight, or the
 * Principled BSDF's Lambert cosine and lobes (principled_material.glsl). */
#if defined(LUCENT_PRINCIPLED) && \
    (defined(LUCENT_NORMAL_MAP) || defined(LUCENT_BUMP) || defined(LUCENT_COAT_NORMAL_MAP))
/* Cycles' bump shadowing against the smooth normal (normal_map.glsl), each lobe with its own
 * normal (principled_material.glsl applies the glossy lobes'). */
#  define LIGHT_DIFFUSE(N, L, V) \
    (principled_diffuse(N, L, V) * bump_shadowing_term(smooth_normal, N, L, true))
#  define LIGHT_SPECULAR(N, L, V, T, B, i) principled_lobes(N, L, V)
#elif defined(LUCENT_PRINCIPLED)
#  define LIGHT_DIFFUSE(N, L, V) principled_diffuse(N, L, V)
#  define LIGHT_SPECULAR(N, L, V, T, B, i) principled_lobes(N, L, V)
#else
#  define LIGHT_DIFFUSE(N, L, V) material_diffuse(N, L, V)
#  define LIGHT_SPECULAR(N, L, V, T, B, i) material_specular(N, L, V, T, B, i)
#endif

#if defined(LUCENT_PRINCIPLED) && defined(LUCENT_LIGHT_DISC_SAMPLES)
/* The GGX alpha of the sharpest glossy lobe at this pixel (a mixed shader's two stacks). */
float principled_narrowest_alpha()
{
  float alpha = principled_w.alpha;
#  ifdef LUCENT_PRINCIPLED_COAT
  alpha = min(alpha, principled_w.coat_alpha);
#  endif
#  ifdef LUCENT_MIX_SHADER
  alpha = min(alpha, principled_b_w.alpha);
#    ifdef LUCENT_B_PRINCIPLED_COAT
  alpha = min(alpha, principled_b_w.coat_alpha);
#    endif
#  endif
  return alpha;
}

/* R2, the plastic number's low-discrepancy sequence (Roberts 2018): point k of any run of it
 * fills [0, 1)^2 evenly, so the AA samples taking successive runs cover the emitter together. */
#define LUCENT_R2 vec2(0.75487766624669276, 0.56984029099805327)

/* Glossy light from area light i per unit irradiance (of `solid_angle` = |Phi|): the lobes
 * integrated over the emitter by multiple importance sampling (Veach 1995, balance heuristic)
 * of `count` points uniform on its area and `count` directions of the narrowest lobe's
 * visible normals (ggx_sampling.glsl) that hit it; either alone fails somewhere (a sharp
 * lobe's highlight on a big light, a rough lobe's tail on a small one). */
vec3 area_light_specular(int i, vec3 P, vec3 N, vec3 V, vec3 T, vec3 B, float solid_angle, int count)
{
  AreaEmitter e = area_emitter(i);
  /* A mirror's lobe (alpha 0) reflects nothing from any light (principled.glsl
   * LUCENT_SINGULAR_ALPHA_SQ); the sampled lobe is kept finite. */
  float alpha = max(principled_narrowest_alpha(), 1e-3);
  vec3 tx, ty;
  orthonormal_frame(N, tx, ty);
  vec3 Vl = vec3(dot(V, tx), dot(V, ty), dot(V, N));
  float first = frame_block.sample_info.x * float(count);
  /* Each pixel shifts the sequence (Cranley-Patterson, the same for all its AA samples, so
   * theirs stay one stratified run): neighbours' errors differ, no pattern across a highlight. */
  vec2 shift = vec2(0.0);
#ifdef GPU_FRAGMENT_SHADER
  uvec2 pixel = uvec2(gl_FragCoord.xy + frame_block.sample_info.zw); /* in the whole frame */
  shift = vec2(pcg3d(uvec3(pixel, uint(i))).xy) * 2.3283064365386963e-10;
#endif
  vec3 sum = vec3(0.0);
  for (int k = 0; k < count; k++) {
    vec2 u = fract(0.5 + (first + float(k)) * LUCENT_R2 + shift);
    /* A point of the emitter: density d^2 / (A cos) in solid angle. */
    vec3 w = area_light_point(e.center, e.half_x, e.half_y, e.ellipse, u) - P;
    float d2 = max(dot(w, w), LUCENT_MIN_DIST_SQ);
    vec3 Lk = w * inversesqrt(d2);
    float cos_light = -dot(e.axis, Lk);
    if (cos_light > 0.0 && dot(N, Lk) > 0.0) {
      float pdf_light = d2 / (e.area * cos_light);
      sum += LIGHT_SPECULAR(N, Lk, V, T, B, i) / (pdf_light + ggx_vndf_pdf(N, V, Lk, alpha));
    }
    /* A direction of the lobe, the same u turned by half a period. */
    vec3 h = ggx_vndf_sample(Vl, alpha, fract(u.yx + 0.5));
    vec3 H = h.x * tx + h.y * ty + h.z * N;
    vec3 Lb = reflect(-V, H);
    float t;
    if (dot(N, Lb) > 0.0 &&
        area_light_hit(P, Lb, e.center, e.half_x, e.half_y, e.axis, e.ellipse, t)) {
      float pdf_light = t * t / (e.area * -dot(e.axis, Lb));
      sum += LIGHT_SPECULAR(N, Lb, V, T, B, i) / (pdf_light + ggx_vndf_pdf(N, V, Lb, alpha));
    }
  }
  return (solid_angle > 0.0) ? sum / (float(count) * solid_angle) : vec3(0.0);
}

/* Glossy light from light i's disc (lights.glsl light_disc_direction), per unit irradiance;
 * an area light over its emitter (area_light_specular); a light with no size from its
 * centre. The count of directions comes from the light block, so the loop compiles once per
 * light rather than unrolled. */
vec3 light_specular(int i, int kind, vec3 P, vec3 N, vec3 L, vec3 V, vec3 T, vec3 B, float solid_angle)
{
  float radius = light_shape(i).z;
  int count = int(light_shape(i).w);
  /* The disc's angular radius against the narrowest glossy lobe's: far below it, the centre
   * is the integral (lights.glsl LUCENT_LIGHT_DISC_MIN_RATIO). */
  vec3 d = light_position_kind(i).xyz - P;
  float angular = (kind == LIGHT_SUN) ? radius :
                                        radius * inversesqrt(max(dot(d, d), LUCENT_MIN_DIST_SQ));
  if (count < 2 || angular < LUCENT_LIGHT_DISC_MIN_RATIO * principled_narrowest_alpha()) {
    return LIGHT_SPECULAR(N, L, V, T, B, i);
  }
  if (LIGHT_IS_AREA(kind)) {
    return area_light_specular(i, P, N, V, T, B, solid_angle, count);
  }
  /* Each AA sample turns the spiral: the samples together cover the disc more densely. */
  float jitter = (frame_block.sample_info.x + 0.5) / max(frame_block.sample_info.y, 1.0);
  bool soft = light_axis(i).w > 0.0;
  vec3 sum = vec3(0.0);
  for (int k = 0; k < LUCENT_LIGHT_DISC_SAMPLES; k++) {
    float weight;
    vec3 Lk = light_disc_direction(kind,
                                   light_position_kind(i).xyz,
                                   light_axis(i).xyz,
                                   radius,
                                   soft,
                                   P,
                                   k,
                                   LUCENT_LIGHT_DISC_SAMPLES,
                                   jitter,
                                   weight);
    sum += weight * LIGHT_SPECULAR(N, Lk, V, T, B, i);
  }
  return sum;
}
#else
#  define light_specular(i, kind, P, N, L, V, T, B, solid_angle) LIGHT_SPECULAR(N, L, V, T, B, i)
#endif

/* A light's diffuse response times its shadow, or with cel bands (cel.glsl) the banded one. */
#ifdef LUCENT_CEL_BANDS
#  define LIGHT_CEL(response, N, V, lit) \
    cel_response(vec3(response), vec3(LIGHT_DIFFUSE(N, N, V)), lit)
#else
#  define LIGHT_CEL(response, N, V, lit) ((response) * (lit))
#endif

/* Light i of the block; `kind` is a constant where the list is unrolled. A light of zero
 * intensity adds nothing and is skipped, its shadow lookups too (a uniform branch: the other
 * lights' frames of a light group's render, core/light_groups.py, cost their test alone). */
#define LUCENT_LIGHT(i, kind) \
  if (any(notEqual(light_intensity(i).rgb, vec3(0.0)))) { \
    /* mat3 from rows (GLSL constructs by columns); read for spots only (texel reads count). */ \
    mat3 spot_frame = mat3(1.0); \
    if (LIGHT_IS_SPOT(kind)) { \
      spot_frame = transpose(mat3(light_spot_x(i).xyz, light_spot_y(i).xyz, light_spot_z(i).xyz)); \
    } \
    LightSample s; \
    if (LIGHT_IS_AREA(kind)) { \
      s = area_light_sample(i, P, N); \
    } \
    else { \
      s = light_sample(kind, \
                       light_position_kind(i).xyz, \
                       light_axis(i).xyz, \
                       light_axis(i).w, \
                       light_intensity(i).rgb, \
                       light_shape(i), \
                       spot_frame, \
                       P); \
    } \
    s.irradiance *= light_window(i, P); \
    float lit = shadow_factor(i, P, N, s.L); \
    vec3 brdf_L = brdf_light(i, s.L); /* generated: s.L, or thesis 7.1.3's */ \
    vec3 light_diffuse = vec3(0.0), light_glossy = vec3(0.0); \
    if (want_diffuse) { \
      light_diffuse = LIGHT_CEL(LIGHT_DIFFUSE(N, brdf_L, V), N, V, lit) * \
                      (s.irradiance * LIGHT_EMBOSS(s.L)); \
    } \
    SHADOW_PASS_ADD(LIGHT_DIFFUSE(N, brdf_L, V) * (s.irradiance * LIGHT_EMBOSS(s.L)), lit) \
    s.irradiance *= lit; \
    if (want_specular) { \
      light_glossy = light_specular(i, kind, P, N, brdf_L, V, T, B, s.solid_angle) * s.irradiance; \
    } \
    sum.diffuse += light_diffuse; \
    sum.specular += light_glossy; \
    LIGHT_GROUP_ADD(i, light_diffuse, light_glossy) \
  }

/* Light i's direction at P (the vertex stage's per-vertex half vectors). */
vec3 light_direction(int i, vec3 P)
{
  mat3 unused = mat3(1.0);
  return light_sample(int(light_position_kind(i).w),
                      light_position_kind(i).xyz,
                      light_axis(i).xyz,
                      light_axis(i).w,
                      light_intensity(i).rgb,
                      light_shape(i),
                      unused,
                      P)
      .L;
}

/* `want_*` are literal constants at every call, so the compiler drops the unused half. */
LightSum sum_lights(vec3 P, vec3 N, vec3 V, vec3 T, vec3 B, bool want_diffuse, bool want_specular)
{
  LightSum sum;
  sum.diffuse = vec3(0.0);
  sum.specular = vec3(0.0);
#ifdef LUCENT_LIGHT_GROUPS
  for (int k = 0; k < LUCENT_LIGHT_GROUPS; k++) {
    group_diffuse[k] = vec3(0.0);
    group_specular[k] = vec3(0.0);
  }
#endif
#ifdef LUCENT_STATIC_LIGHTS
  LUCENT_LIGHT_LIST
#elif defined(LUCENT_LIGHT_TABLE)
  /* The lights of P's grid cell, or every light: the same lights in the same order wherever
   * they reach P, so culled and unculled frames are equal bit for bit. */
  ivec2 range = light_grid_range(P);
  for (int j = 0; j < range.y; j++) {
    int i = (range.x < 0) ? j : light_grid_entry(range.x + j);
    if (light_window(i, P) > 0.0) {
      LUCENT_LIGHT(i, int(light_position_kind(i).w))
    }
  }
  /* What the threshold culled: its ambient cube's irradiance for N, as light along N. */
  if (want_diffuse) {
    sum.diffuse += LIGHT_DIFFUSE(N, N, V) * light_far_field(P, N);
  }
#else
  int count = int(light_block.ambient_count.w);
  for (int i = 0; i < count; i++) {
    LUCENT_LIGHT(i, int(light_position_kind(i).w))
  }
#endif
  return sum;
}
