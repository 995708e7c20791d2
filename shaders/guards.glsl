/* Numerical guards shared by every Lucent shader.
 * Each constant is parsed by addon/reference/guards.py so the float64 twins use the
 * very same values: change them here only. */

/* Smallest squared distance to a point/spot/area light, in m^2. Without it the
 * inverse-square law divides by zero when a surface touches the light's centre.
 * 1e-8 m^2 (0.1 mm) is below any distance a scene in metres resolves. */
#define LUCENT_MIN_DIST_SQ 1e-8

/* Squared length below which a vector is treated as zero by safe_normalize: the
 * result is then the zero vector, so every cosine built from it is 0, not NaN. */
#define LUCENT_MIN_LEN_SQ 1e-20

#define LUCENT_PI 3.14159265358979323846

vec3 safe_normalize(vec3 v)
{
  float len_sq = dot(v, v);
  return (len_sq > LUCENT_MIN_LEN_SQ) ? v * inversesqrt(len_sq) : vec3(0.0);
}
