/* Specular terms. Needs guards.glsl. Float64 twin: addon/reference/specular.py.
 * Formulas, deviations from the thesis and measured errors: docs/LIGHTING_MODELS.md.
 *
 * What each function returns, as the factor f in  outgoing = ks * spec_color * f * E  with E
 * the irradiance at normal incidence from light_sample() (lights.glsl):
 *   - thesis forms, NO cosine factor (the thesis's out = lobe * in):
 *       specular_phong = (R.V)^n, specular_blinn_phong = (N.H)^n,
 *       specular_schlick = Schlick's rational approximation of (R.V)^n;
 *     they are dimensionless lobes in [0, 1] (not BRDFs; not energy-normalised).
 *   - BRDF * cos(theta_i), per unit specular albedo (rho_s = 1), like diffuse.glsl:
 *       specular_ward_iso, specular_ward_aniso, specular_ward_aniso_fast (1/sr, 4 pi
 *       normalisation of Ward 1992), specular_phong_normalized, specular_blinn_phong_normalized.
 *
 * Conventions and limits (every output is finite and >= 0):
 *   - N, L, V are unit vectors or zero (safe_normalize's output); H may have any length (an
 *     interpolated per-vertex H is shortened) and is normalised here; T, B are unit or zero.
 *   - N.L <= 0 or N.V <= 0 (light or viewer behind the surface, N.L = 0 exactly, zero-length
 *     vectors) returns 0. specular_blinn_phong sees neither L nor V: the caller gates it (the
 *     normalised Blinn-Phong gates N.L itself).
 *   - A lobe cosine x <= 0 gives 0 for every exponent, n = 0 included (pow(0, 0) and pow of a
 *     negative base are undefined in GLSL): the lobe is the half-space x > 0, where x^0 = 1.
 *     Exponents n < 0 are taken as 0.
 *   - L = -V has no half vector: half_vector returns 0 (and then N.H = 0 gives 0).
 *   - H perpendicular to N: tan(theta_h) is infinite, Ward's exp(-tan^2 / s^2) -> 0: returns 0.
 *   - Ward roughness below LUCENT_MIN_ROUGHNESS is raised to it (sigma -> 0 is a mirror).
 *   - Ward's 1/sqrt(N.L N.V) uses max(N.L N.V, LUCENT_WARD_MIN_NOL_NOV). */

/* Blinn 1977: the unit vector halfway between L and V; 0 when L = -V. */
vec3 half_vector(vec3 L, vec3 V)
{
  return safe_normalize(L + V);
}

/* x^e for a lobe cosine: 0 where x <= 0 (any e), x clamped to <= 1 (float rounding of unit
 * dot products), e < 0 taken as 0. */
float specular_lobe_pow(float x, float e)
{
  if (x <= 0.0) {
    return 0.0;
  }
  return pow(clamp(x, LUCENT_POW_MIN_BASE, 1.0), max(e, 0.0));
}

/* Anisotropy frame (thesis 6.6.4): T = N x direction, B = N x T; both 0 if direction || N. */
void anisotropy_frame(vec3 N, vec3 direction, out vec3 T, out vec3 B)
{
  T = safe_normalize(cross(N, direction));
  B = cross(N, T);
}

/* Phong 1975: (R.V)^n, R = reflect(-L, N); no cosine factor (thesis form). */
float specular_phong(vec3 N, vec3 L, vec3 V, float n)
{
  if (dot(N, L) <= 0.0 || dot(N, V) <= 0.0) {
    return 0.0;
  }
  vec3 R = reflect(-L, N);
  return specular_lobe_pow(dot(R, V), n);
}

/* Blinn 1977: (N.H)^n, H normalised here (may be a per-vertex interpolated H); no cosine
 * factor; the caller gates N.L > 0 and N.V > 0. */
float specular_blinn_phong(vec3 N, vec3 H, float n)
{
  return specular_lobe_pow(dot(N, safe_normalize(H)), n);
}

/* Schlick 1994: (R.V)^n ~ t / (n - (n - 1) t), t = R.V clamped to [0, 1], evaluated as
 * t / (n (1 - t) + t): the same rational, with a denominator >= t > 0 (no cancellation to 0
 * at large n). No cosine factor (thesis form). */
float specular_schlick(vec3 N, vec3 L, vec3 V, float n)
{
  if (dot(N, L) <= 0.0 || dot(N, V) <= 0.0) {
    return 0.0;
  }
  float t = min(dot(reflect(-L, N), V), 1.0);
  if (t <= 0.0) {
    return 0.0;
  }
  float e = max(n, 0.0);
  return t / (e * (1.0 - t) + t);
}

/* Ward 1992 normalisation times cos(theta_i): N.L / (4 pi ax ay sqrt(N.L N.V)), guarded. */
float ward_normalization(float NoL, float NoV, float ax, float ay)
{
  return NoL * inversesqrt(max(NoL * NoV, LUCENT_WARD_MIN_NOL_NOV)) /
         (4.0 * LUCENT_PI * ax * ay);
}

/* Ward 1992, isotropic: exp(-tan^2(theta_h) / s^2) / (4 pi s^2 sqrt(N.L N.V)) * N.L. */
float specular_ward_iso(vec3 N, vec3 L, vec3 V, float sigma)
{
  float NoL = dot(N, L);
  float NoV = dot(N, V);
  if (NoL <= 0.0 || NoV <= 0.0) {
    return 0.0;
  }
  vec3 H = half_vector(L, V);
  float NoH = dot(N, H);
  if (NoH <= 0.0) {
    return 0.0;
  }
  vec3 NxH = cross(N, H);
  float tan2 = dot(NxH, NxH) / max(NoH * NoH, LUCENT_WARD_MIN_NOH_SQ);
  float s = max(sigma, LUCENT_MIN_ROUGHNESS);
  return exp(-tan2 / (s * s)) * ward_normalization(NoL, NoV, s, s);
}

/* What both anisotropic Ward forms share: false (the result is 0) when the light, the eye or
 * H is behind the surface; else N.L, N.V, N.H, the guarded roughnesses and
 * (H.T / ax)^2 + (H.B / ay)^2. */
bool ward_aniso_terms(vec3 N,
                      vec3 L,
                      vec3 V,
                      vec3 T,
                      vec3 B,
                      float sx,
                      float sy,
                      out float NoL,
                      out float NoV,
                      out float NoH,
                      out float ax,
                      out float ay,
                      out float slope_sq)
{
  NoL = dot(N, L);
  NoV = dot(N, V);
  NoH = 0.0;
  ax = max(sx, LUCENT_MIN_ROUGHNESS);
  ay = max(sy, LUCENT_MIN_ROUGHNESS);
  slope_sq = 0.0;
  if (NoL <= 0.0 || NoV <= 0.0) {
    return false;
  }
  vec3 H = half_vector(L, V);
  NoH = dot(N, H);
  if (NoH <= 0.0) {
    return false;
  }
  float hx = dot(H, T) / ax;
  float hy = dot(H, B) / ay;
  slope_sq = hx * hx + hy * hy;
  return true;
}

/* Ward 1992, anisotropic, exact exponent -tan^2(theta_h)(cos^2 phi / sx^2 + sin^2 phi / sy^2)
 * = -((H.T / sx)^2 + (H.B / sy)^2) / (H.N)^2; normalisation 1 / (4 pi sx sy sqrt(N.L N.V)). */
float specular_ward_aniso(vec3 N, vec3 L, vec3 V, vec3 T, vec3 B, float sx, float sy)
{
  float NoL, NoV, NoH, ax, ay, slope_sq;
  if (!ward_aniso_terms(N, L, V, T, B, sx, sy, NoL, NoV, NoH, ax, ay, slope_sq)) {
    return 0.0;
  }
  float exponent = slope_sq / max(NoH * NoH, LUCENT_WARD_MIN_NOH_SQ);
  return exp(-exponent) * ward_normalization(NoL, NoV, ax, ay);
}

/* Ward 1992 as the thesis's shader evaluates it: exponent -2 ((H.T/sx)^2 + (H.B/sy)^2) / (1 + H.N)
 * (cheaper, and NOT the exact exponent: ratio 2 cos^2 / (1 + cos) of theta_h, 0.98 at 10 deg,
 * 0.80 at 30, 0.33 at 60); same normalisation and guards as specular_ward_aniso. */
float specular_ward_aniso_fast(vec3 N, vec3 L, vec3 V, vec3 T, vec3 B, float sx, float sy)
{
  float NoL, NoV, NoH, ax, ay, slope_sq;
  if (!ward_aniso_terms(N, L, V, T, B, sx, sy, NoL, NoV, NoH, ax, ay, slope_sq)) {
    return 0.0;
  }
  float exponent = 2.0 * slope_sq / (1.0 + NoH);
  return exp(-exponent) * ward_normalization(NoL, NoV, ax, ay);
}

/* Lafortune & Willems 1994 normalisation of Phong 1975: (n+2)/(2 pi) (R.V)^n max(N.L, 0);
 * reflects exactly 1 at normal incidence, less elsewhere. */
float specular_phong_normalized(vec3 N, vec3 L, vec3 V, float n)
{
  float e = max(n, 0.0);
  return specular_phong(N, L, V, e) * ((e + 2.0) / (2.0 * LUCENT_PI)) * max(dot(N, L), 0.0);
}

/* Blinn 1977, energy-normalised with the exact factor of the (N.H)^n cos lobe at normal
 * incidence, (n+2)(n+4) / (8 pi (2^(-n/2) + n)) (Akenine-Moller et al., Real-Time Rendering,
 * 3rd ed., 7.6): the usual (n+8)/(8 pi) approximation reflects up to 7.5 % more than it
 * receives (measured: 1.0748 at n = 10), this one exactly 1 at normal incidence and less
 * elsewhere. The caller gates N.V > 0. */
float specular_blinn_phong_normalized(vec3 N, vec3 H, vec3 L, float n)
{
  float NoL = dot(N, L);
  if (NoL <= 0.0) {
    return 0.0;
  }
  float e = max(n, 0.0);
  float norm = (e + 2.0) * (e + 4.0) / (8.0 * LUCENT_PI * (exp2(-0.5 * e) + e));
  return specular_blinn_phong(N, H, e) * norm * NoL;
}
