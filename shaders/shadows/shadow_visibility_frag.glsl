/* Each light's shadow at the pixels' centres (addon/core/shadows/visibility_plan.py): for
 * the four lights layer_lights names (-1: none), one a channel, the share reaching the surface the
 * centre sees (the data pass's world position and normal), looked up as the surfaces do
 * (shadows.glsl light_shadow, towards the light as shading.glsl's LUCENT_LIGHT takes it) with
 * the filter's taps turned as LUCENT_VISIBILITY_TURNS AA samples turn them, averaged. 1 where
 * a light casts no shadow, there is no light or no surface. Needs guards, lights_data, lights,
 * area_lights, area_light_sample, shadow_math and shadows (LUCENT_SHADOW_TURN defined as
 * shadow_turn). */

float light_visibility(int i, vec3 P, vec3 N)
{
  int kind = int(light_position_kind(i).w);
  vec3 L;
  if (kind == LIGHT_AREA) {
    L = area_light_sample(i, P, N).L;
  }
  else {
    L = light_sample(kind,
                     light_position_kind(i).xyz,
                     light_axis(i).xyz,
                     light_axis(i).w,
                     light_intensity(i).rgb,
                     light_shape(i),
                     mat3(1.0),
                     P)
            .L;
  }
  shadow_turn = 0.0;
  float lit = light_shadow(i, P, N, L);
  /* A pixel whose first turn is wholly lit or wholly shadowed (every tap, or no blocker in
   * the search) keeps it: most pixels of most lights are, and their further turns would find
   * the same but at a penumbra's rim (exact for NONE and PCF, whose taps do not turn). */
  if (lit == 0.0 || lit == 1.0) {
    return lit;
  }
  for (int k = 1; k < LUCENT_VISIBILITY_TURNS; k++) {
    shadow_turn = float(k);
    lit += light_shadow(i, P, N, L);
  }
  return lit / float(LUCENT_VISIBILITY_TURNS);
}

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 N = texelFetch(data_normal, pixel, 0).xyz;
  vec3 P = texelFetch(data_position, pixel, 0).xyz;
  vec4 visibility = vec4(1.0);
  if (dot(N, N) > 0.0) { /* a zero normal is the background */
    for (int c = 0; c < 4; c++) {
      if (layer_lights[c] >= 0) {
        visibility[c] = light_visibility(layer_lights[c], P, N);
      }
    }
  }
  out_visibility = visibility;
}
