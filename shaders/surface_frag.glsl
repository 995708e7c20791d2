/* Surface fragment stage: per-pixel lighting of one material by every light in the block,
 * plus the world as constant ambient. Needs guards, lights, diffuse, texture_sampling. */
void main()
{
#ifdef LUCENT_CAMERA_DEPTH
  out_depth = v_depth;
#endif
#ifdef LUCENT_HOLDOUT
  out_color = vec4(0.0);
#else
  /* Cycles shades the side the camera sees: flip the normal on back faces. */
  vec3 N = safe_normalize(v_normal);
  N = gl_FrontFacing ? N : -N;
#  ifdef LUCENT_BASE_TEXTURE
  vec3 albedo = texture_linear_repeat(base_texture, v_uv).rgb;
#  else
  vec3 albedo = base_color.rgb;
#  endif
  /* Uniform environment of radiance A over the hemisphere: integral of A * (albedo/pi) * cos
   * gives albedo * A. */
  vec3 radiance = albedo * light_block.ambient_count.rgb;
  /* Light i of the block; `kind` is a constant where the list is unrolled. */
#  define LUCENT_LIGHT(i, kind) \
    { \
      /* mat3 from rows: GLSL constructs by columns, so transpose. */ \
      mat3 spot_frame = transpose(mat3(light_block.spot_x[i].xyz, \
                                       light_block.spot_y[i].xyz, \
                                       light_block.spot_z[i].xyz)); \
      LightSample s = light_sample(kind, \
                                   light_block.position_kind[i].xyz, \
                                   light_block.axis[i].xyz, \
                                   light_block.axis[i].w, \
                                   light_block.intensity[i].rgb, \
                                   light_block.shape[i], \
                                   spot_frame, \
                                   v_world_position); \
      radiance += albedo * diffuse_lambert(dot(N, s.L)) * s.irradiance; \
    }
#  ifdef LUCENT_STATIC_LIGHTS
  LUCENT_LIGHT_LIST
#  else
  int count = int(light_block.ambient_count.w);
  for (int i = 0; i < count; i++) {
    LUCENT_LIGHT(i, int(light_block.position_kind[i].w))
  }
#  endif
  out_color = vec4(radiance, 1.0);
#endif
}
