/* Diffuse BRDF terms, each returning BRDF * cos(theta_i) per unit albedo, so that
 * outgoing radiance = albedo * diffuse_term * irradiance_at_normal_incidence.
 * Needs guards.glsl. Float64 twin: addon/reference/diffuse.py. */

/* Lambert 1760: f = albedo / pi. */
float diffuse_lambert(float NoL)
{
  return max(NoL, 0.0) / LUCENT_PI;
}

/* N, L, V below are unit vectors or zero (safe_normalize's output). Every V-dependent term is
 * 0 where N.L <= 0 or N.V <= 0 (light or viewer behind the surface, zero-length vectors): the
 * documented limit. */

/* Oren & Nayar 1994, qualitative model: f = (A + B max(0, cos C) sin(alpha) tan(beta)) / pi,
 * alpha = max(theta_i, theta_r), beta = min, C the azimuth between L and V in the tangent
 * plane. A = 1 - 0.5 s^2/(s^2+0.33), B = 0.45 s^2/(s^2+0.09) depend only on sigma: the CPU
 * precomputes them (lucent.reference.diffuse.oren_nayar_ab). sigma = 0 (A=1, B=0) returns
 * diffuse_lambert(N.L) exactly. */
float diffuse_oren_nayar(vec3 N, vec3 L, vec3 V, float A, float B)
{
  float NoL = dot(N, L);
  float NoV = dot(N, V);
  if (NoL <= 0.0 || NoV <= 0.0) {
    return 0.0;
  }
  /* Sines from the cross product: accurate near the normal, where 1 - cos^2 cancels. */
  float sin_i = length(cross(N, L));
  float sin_r = length(cross(N, V));
  /* The larger angle has the smaller cosine. */
  bool light_lower = NoL < NoV;
  float sin_alpha = light_lower ? sin_i : sin_r;
  float sin_beta = light_lower ? sin_r : sin_i;
  float cos_beta = max(NoL, NoV);
  float tan_beta = sin_beta / max(cos_beta, LUCENT_ON_MIN_COS);
  /* cos C from the normalised projections; a projection is 0 when L or V is along N. */
  vec3 L_t = safe_normalize(L - N * NoL);
  vec3 V_t = safe_normalize(V - N * NoV);
  float cos_c = max(dot(L_t, V_t), 0.0);
  return diffuse_lambert(NoL) * (A + B * cos_c * sin_alpha * tan_beta);
}

/* Minnaert 1941: f cos = (N.L)^m (N.V)^(m-1) / pi = (N.L / pi) (N.L N.V)^(m-1); m = 1 returns
 * diffuse_lambert(N.L) exactly. m < 0 is taken as 0; N.V is floored at LUCENT_MINNAERT_MIN_NOV
 * when m < 1, where (N.V)^(m-1) diverges at grazing view. */
float diffuse_minnaert(float NoL, float NoV, float m)
{
  if (NoL <= 0.0 || NoV <= 0.0) {
    return 0.0;
  }
  float k = max(m, 0.0) - 1.0;
  float nov = (k < 0.0) ? max(NoV, LUCENT_MINNAERT_MIN_NOV) : NoV;
  float darkening = (k == 0.0) ? 1.0 : pow(max(NoL * nov, LUCENT_POW_MIN_BASE), k);
  return diffuse_lambert(NoL) * darkening;
}
