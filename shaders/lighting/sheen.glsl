/* The Principled BSDF's sheen layer as Cycles evaluates it (kernel/closure/bsdf_sheen.h):
 * Zeltner, Burley and Chiang's microfiber sheen (SIGGRAPH 2022), a linearly transformed
 * cosine. Cycles reads its coefficients and albedo from a 32 x 32 table; these are the
 * paper's rational fits of the same quantities. Float64 twin: addon/reference/sheen.py.
 * Needs guards.glsl and lights.glsl (orthonormal_frame). */

/* Cycles' bsdf_sheen_setup clamps the roughness to [1e-3, 1] (twin: SHEEN_MIN_ROUGHNESS). */
#define LUCENT_SHEEN_MIN_ROUGHNESS 1e-3
/* Below this LTC scale or albedo Cycles drops the closure (twin: SHEEN_MIN_VALUE). */
#define LUCENT_SHEEN_MIN_VALUE 1e-5

/* (a, b, albedo): the inverse LTC [[a, 0, b], [0, a, 0], [0, 0, 1]] at view cosine mu. */
vec3 sheen_ltc(float mu, float roughness)
{
  float x = clamp(mu, 0.0, 1.0);
  float y = clamp(roughness, LUCENT_SHEEN_MIN_ROUGHNESS, 1.0);
  float a = (2.58126 * x + 0.813703 * y) * y / (1.0 + 0.310327 * x * x + 2.60994 * x * y);
  float b = sqrt(1.0 - x) * (y - 1.0) * y * y * y /
            (0.0000254053 + 1.71228 * x - 1.71506 * x * y + 1.34174 * y * y);
  float s = y * (0.0206607 + 1.58491 * y) / (0.0379424 + y * (1.32227 + y));
  float m = y * (-0.193854 + y * (-1.14885 + y * (1.7932 - 0.95943 * y * y))) / (0.046391 + y);
  float o = y * (0.000654023 + (-0.0207818 + 0.119681 * y) * y) / (1.26264 + y * (-1.92021 + y));
  float t = (x - m) / s;
  float albedo = clamp(exp(-0.5 * t * t) / (s * sqrt(2.0 * LUCENT_PI)) + o, 0.0, 1.0);
  bool empty = abs(a) < LUCENT_SHEEN_MIN_VALUE || albedo < LUCENT_SHEEN_MIN_VALUE;
  return vec3(a, b, empty ? 0.0 : albedo);
}

/* Cycles' make_orthonormals_safe_tangent(N, V): T towards V, B = N x V normalised. */
void sheen_frame(vec3 N, vec3 V, out vec3 T, out vec3 B)
{
  B = cross(N, V);
  float len_sq = dot(B, B);
  if (len_sq > 1e-18) {
    B *= inversesqrt(len_sq);
  }
  else {
    vec3 unused;
    orthonormal_frame(N, B, unused); /* lights.glsl */
  }
  T = cross(B, N);
}

/* The normalised LTC towards L (f * cos per unit albedo) in the frame (T, B, N). */
float sheen_lobe(vec3 N, vec3 T, vec3 B, vec3 L, float a, float b)
{
  float x = dot(L, T), y = dot(L, B), z = dot(L, N);
  if (z <= 0.0) {
    return 0.0;
  }
  float u = a * x + b * z, v = a * y;
  float len_sq = u * u + v * v + z * z;
  float r = a / len_sq;
  return z / LUCENT_PI * r * r;
}
