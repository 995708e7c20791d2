/* The pure maths of the shadow-map lookup (no textures, no blocks), so the probe tests can
 * hold it to its float64 twin, addon/reference/shadow_math.py. Needs guards.glsl. */

/* tan(theta) of the slope bias is capped: at grazing light the lit side is < 1/100 of the
 * irradiance anyway, and an unbounded bias would detach contact shadows. */
#define LUCENT_SHADOW_MAX_TAN 10.0

/* The cube face (+X, -X, +Y, -Y, +Z, -Z: 0..5) that sees direction d: its major axis. */
int cube_face(vec3 d)
{
  vec3 a = abs(d);
  return (a.x >= a.y && a.x >= a.z) ? (d.x > 0.0 ? 0 : 1) :
         (a.y >= a.z)               ? (d.y > 0.0 ? 2 : 3) :
                                      (d.z > 0.0 ? 4 : 5);
}

/* The pure part of the bias (float64 twin: addon/reference/shadow_math.py). With NoL = |N.L|:
 * the lookup point moves along the normal, towards the light's side, by
 * normal_offset * texel * sin(theta) (none when facing the light), and the receiver's distance
 * shrinks by texel * (bias_constant + bias_slope * tan(theta)), tan capped at LUCENT_SHADOW_MAX_TAN. */
vec3 shadow_offset_point(vec3 P, vec3 N, vec3 L, float texel, float normal_offset)
{
  float NoL = clamp(abs(dot(N, L)), 0.0, 1.0);
  float sin_theta = sqrt(max(1.0 - NoL * NoL, 0.0));
  vec3 towards_light = (dot(N, L) >= 0.0) ? N : -N;
  return P + towards_light * (normal_offset * texel * sin_theta);
}

/* tan(theta) of N against L (|N.L|), capped at LUCENT_SHADOW_MAX_TAN: how much nearer the
 * light the receiver's plane comes per unit of distance across the map. PCSS's wide kernels
 * bias each tap by it (shadows.glsl shadow_disc_filter), or a sloped or curved receiver finds
 * itself as a blocker, acne that grows with the light's size. */
float shadow_tan_theta(vec3 N, vec3 L)
{
  float NoL = clamp(abs(dot(N, L)), 0.0, 1.0);
  float sin_theta = sqrt(max(1.0 - NoL * NoL, 0.0));
  return min(sin_theta / max(NoL, LUCENT_MIN_LEN_SQ), LUCENT_SHADOW_MAX_TAN);
}

float shadow_depth_bias(vec3 N, vec3 L, float texel, float bias_constant, float bias_slope)
{
  return texel * (bias_constant + bias_slope * shadow_tan_theta(N, L));
}

/* PCSS (Fernando 2005), similar triangles: the penumbra width in world units behind a blocker
 * at `blocker` for a receiver at `receiver` (distances from the light); a sun's
 * `light_radius` is tan(angle / 2). */
float pcss_penumbra(float receiver, float blocker, float light_radius, bool perspective)
{
  float gap = max(receiver - blocker, 0.0);
  return perspective ? gap * light_radius / max(blocker, LUCENT_MIN_DIST_SQ) : gap * light_radius;
}

/* The Shadow pass (EEVEE's, eevee_deferred_light_frag.glsl): the lights' diffuse light with
 * their shadows over the same without, per channel (0 in a channel no light reaches, as
 * EEVEE's safe_rcp), averaged over the three. */
float shadow_pass_value(vec3 lit, vec3 unshadowed)
{
  bvec3 reached = greaterThan(unshadowed, vec3(LUCENT_PASS_MIN_LIGHT));
  vec3 through = lit / max(unshadowed, vec3(LUCENT_PASS_MIN_LIGHT));
  return dot(through * vec3(reached), vec3(1.0 / 3.0));
}
