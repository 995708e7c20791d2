/* Diffuse BRDF terms, each returning BRDF * cos(theta_i) per unit albedo, so that
 * outgoing radiance = albedo * diffuse_term * irradiance_at_normal_incidence.
 * Needs guards.glsl. Float64 twin: addon/reference/diffuse.py. */

/* Lambert 1760: f = albedo / pi. */
float diffuse_lambert(float NoL)
{
  return max(NoL, 0.0) / LUCENT_PI;
}
