/* A material's lighting: one diffuse and one specular model, chosen by defines so a shader
 * holds only the models its material uses (thesis 6.5/6.6), summed over the frame's lights.
 * Used by the vertex stage (flat, Gouraud, hybrid) and the fragment stage (per pixel, hybrid).
 * Needs guards, lights, diffuse, specular (when a specular model is set), the light, frame and
 * material blocks. */

/* Per unit albedo: BRDF * cos, see diffuse.glsl. */
float material_diffuse(vec3 N, vec3 L, vec3 V)
{
#if defined(LUCENT_DIFFUSE_OREN_NAYAR)
  return diffuse_oren_nayar(N, L, V, material_block.roughness.x, material_block.roughness.y);
#elif defined(LUCENT_DIFFUSE_MINNAERT)
  return diffuse_minnaert(dot(N, L), dot(N, V), material_block.weights.w);
#else
  return diffuse_lambert(dot(N, L));
#endif
}

/* The half vector of light i: interpolated from the vertices for the first
 * LUCENT_VERTEX_HALF_MAX lights where the material asks for the thesis's cheaper per-vertex H
 * (6.6.2), else exact per pixel. */
#ifdef LUCENT_SPECULAR_BLINN_PHONG
vec3 light_half_vector(vec3 L, vec3 V, int i)
{
#  if defined(LUCENT_VERTEX_HALF_VECTOR) && defined(GPU_FRAGMENT_SHADER)
  if (i == 0) {
    return v_half_0;
  }
  if (i == 1) {
    return v_half_1;
  }
  if (i == 2) {
    return v_half_2;
  }
  if (i == 3) {
    return v_half_3;
  }
#  endif
  return half_vector(L, V);
}
#endif

/* Per unit specular weight and colour: see specular.glsl for what each model returns. */
float material_specular(vec3 N, vec3 L, vec3 V, vec3 T, vec3 B, int i)
{
  float n = material_block.weights.z;
#if defined(LUCENT_SPECULAR_PHONG)
#  ifdef LUCENT_ENERGY_NORMALIZED
  return specular_phong_normalized(N, L, V, n);
#  else
  return specular_phong(N, L, V, n);
#  endif
#elif defined(LUCENT_SPECULAR_BLINN_PHONG)
#  ifdef LUCENT_ENERGY_NORMALIZED
  return specular_blinn_phong_normalized(N, light_half_vector(L, V, i), L, n);
#  else
  /* specular_blinn_phong sees only N and H: light and eye must be in front here. */
  return (dot(N, L) > 0.0 && dot(N, V) > 0.0) ?
             specular_blinn_phong(N, light_half_vector(L, V, i), n) :
             0.0;
#  endif
#elif defined(LUCENT_SPECULAR_SCHLICK)
  return specular_schlick(N, L, V, n);
#elif defined(LUCENT_SPECULAR_WARD_ISO)
  return specular_ward_iso(N, L, V, material_block.roughness.z);
#elif defined(LUCENT_SPECULAR_WARD_ANISO)
#  ifdef LUCENT_WARD_FAST
  return specular_ward_aniso_fast(
      N, L, V, T, B, material_block.anisotropy.x, material_block.anisotropy.y);
#  else
  return specular_ward_aniso(
      N, L, V, T, B, material_block.anisotropy.x, material_block.anisotropy.y);
#  endif
#else
  return 0.0;
#endif
}

/* Direction to the eye: towards the camera, or against the view axis for orthographic. */
vec3 view_direction(vec3 P)
{
  return (frame_block.camera_position.w > 0.5) ?
             safe_normalize(frame_block.camera_position.xyz - P) :
             -frame_block.camera_forward.xyz;
}

/* The tangent frame only anisotropic Ward reads (specular.glsl's anisotropy_frame). */
void material_tangent_frame(vec3 N, out vec3 T, out vec3 B)
{
#ifdef LUCENT_SPECULAR_WARD_ANISO
  anisotropy_frame(N, mat3(model_matrix) * material_block.anisotropy_direction.xyz, T, B);
#else
  T = vec3(0.0);
  B = vec3(0.0);
#endif
}

/* Fraction of light i reaching P: shadows.glsl's lookup where the frame has shadow maps. */
float shadow_mask_lit(sampler2D mask)
{
#ifdef GPU_FRAGMENT_SHADER
  return (texelFetch(mask, ivec2(gl_FragCoord.xy), 0).r > 0.5) ? 0.0 : 1.0;
#else
  return 1.0; /* the vertex stage has no pixel: per-vertex lighting ignores volumes */
#endif
}

float shadow_factor(int i, vec3 P, vec3 N, vec3 L)
{
  float lit = 1.0;
#ifdef LUCENT_SHADOWS
  lit = light_shadow(i, P, N, L);
#endif
  /* Shadow volumes: this sample's count, one screen-space mask per light. */
#ifdef LUCENT_MASK_LIGHT_0
  lit *= (i == LUCENT_MASK_LIGHT_0) ? shadow_mask_lit(shadow_mask_0) : 1.0;
#endif
#ifdef LUCENT_MASK_LIGHT_1
  lit *= (i == LUCENT_MASK_LIGHT_1) ? shadow_mask_lit(shadow_mask_1) : 1.0;
#endif
#ifdef LUCENT_MASK_LIGHT_2
  lit *= (i == LUCENT_MASK_LIGHT_2) ? shadow_mask_lit(shadow_mask_2) : 1.0;
#endif
#ifdef LUCENT_MASK_LIGHT_3
  lit *= (i == LUCENT_MASK_LIGHT_3) ? shadow_mask_lit(shadow_mask_3) : 1.0;
#endif
  return lit;
}

struct LightSum {
  vec3 diffuse;  /* sum of material_diffuse * irradiance */
  vec3 specular; /* sum of material_specular * irradiance */
};

/* Light i of the block; `kind` is a constant where the list is unrolled. */
#define LUCENT_LIGHT(i, kind) \
  { \
    /* mat3 from rows: GLSL constructs by columns, so transpose. */ \
    mat3 spot_frame = transpose( \
        mat3(light_block.spot_x[i].xyz, light_block.spot_y[i].xyz, light_block.spot_z[i].xyz)); \
    LightSample s = light_sample(kind, \
                                 light_block.position_kind[i].xyz, \
                                 light_block.axis[i].xyz, \
                                 light_block.axis[i].w, \
                                 light_block.intensity[i].rgb, \
                                 light_block.shape[i], \
                                 spot_frame, \
                                 P); \
    s.irradiance *= shadow_factor(i, P, N, s.L); \
    if (want_diffuse) { \
      sum.diffuse += material_diffuse(N, s.L, V) * s.irradiance; \
    } \
    if (want_specular) { \
      sum.specular += material_specular(N, s.L, V, T, B, i) * s.irradiance; \
    } \
  }

/* Light i's direction at P (the vertex stage's per-vertex half vectors). */
vec3 light_direction(int i, vec3 P)
{
  mat3 unused = mat3(1.0);
  return light_sample(int(light_block.position_kind[i].w),
                      light_block.position_kind[i].xyz,
                      light_block.axis[i].xyz,
                      light_block.axis[i].w,
                      light_block.intensity[i].rgb,
                      light_block.shape[i],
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
#ifdef LUCENT_STATIC_LIGHTS
  LUCENT_LIGHT_LIST
#else
  int count = int(light_block.ambient_count.w);
  for (int i = 0; i < count; i++) {
    LUCENT_LIGHT(i, int(light_block.position_kind[i].w))
  }
#endif
  return sum;
}
