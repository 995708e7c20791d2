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

/* A light pass is divided by its colour pass (Glossy Direct by Glossy Color, as Cycles divides
 * them at read-out); a channel whose colour is below this reads 0 instead of an overflow. */
#define LUCENT_PASS_MIN_COLOR 1e-8

/* The Shadow pass divides the lights' diffuse light with shadows by the same without; a
 * channel whose unshadowed light is below this (no light reaches it) reads 0, as EEVEE's
 * safe_rcp gives for none. 1e-12 W/m^2 is far below any light a frame shows. */
#define LUCENT_PASS_MIN_LIGHT 1e-12

vec3 safe_normalize(vec3 v)
{
  float len_sq = dot(v, v);
  return (len_sq > LUCENT_MIN_LEN_SQ) ? v * inversesqrt(len_sq) : vec3(0.0);
}

/* ---- Lighting-model guards (diffuse.glsl, specular.glsl); see docs/LIGHTING_MODELS.md. ---- */

/* Smallest base handed to pow() where the base is known to be > 0. GLSL's pow(x, y) is
 * exp2(y * log2(x)): undefined for x < 0, and for x = 0 with y <= 0; a float32 product of two
 * small cosines can also underflow or be flushed to 0, making pow(0, 0) = exp2(0 * -inf) = NaN.
 * 1e-30 is a normal float32 (min normal 1.2e-38), so log2 stays finite; 1e-30^n is 0 or
 * negligible for every exponent n >= 1, and 1 for n = 0. */
#define LUCENT_POW_MIN_BASE 1e-30

/* Floor of the cosine under tan(beta) = sin(beta) / cos(beta) in Oren-Nayar. cos(beta) =
 * max(N.L, N.V) >= N.L > 0 wherever the term is evaluated, so the floor only keeps a
 * flushed-to-zero denominator finite; N.L * tan(beta) <= sin(beta) <= 1 stays bounded. */
#define LUCENT_ON_MIN_COS 1e-30

/* Floor of N.V in Minnaert's (N.V)^(m - 1) when m < 1, where it diverges as N.V -> 0 (limb
 * brightening without bound). 2^-7 is the view cosine at 89.55 deg: the factor is capped at
 * 128^(1 - m) (128 at m = 0, 11.3 at m = 0.5). m >= 1 is not floored. */
#define LUCENT_MINNAERT_MIN_NOV 0.0078125

/* Floor of N.L * N.V under Ward's 1 / sqrt(N.L N.V), which diverges at grazing angles
 * (Ward 1992's sqrt is not energy-conserving there). 2^-7 as in Filament's
 * inversesqrt(max(NoL * NoV, 2^-7))-style visibility guards: the factor N.L / sqrt(N.L N.V)
 * is capped at 1 / sqrt(2^-7) = 11.3, and it is unchanged for N.L N.V >= 2^-7
 * (both angles below ~85 deg). */
#define LUCENT_WARD_MIN_NOL_NOV 0.0078125

/* Floor of (N.H)^2 under tan^2(theta_h) = |N x H|^2 / (N.H)^2 (Ward's exponent), which
 * diverges as N.H -> 0: the exponent then reaches ~-1e20 / sigma^2 and exp() gives 0, the
 * limit, without a division by zero. (The sine comes from the cross product, which stays
 * accurate near N = H where 1 - (N.H)^2 cancels in float32.) */
#define LUCENT_WARD_MIN_NOH_SQ 1e-20

/* Smallest Ward roughness (sigma, sigma_x, sigma_y). sigma -> 0 is a mirror (a Dirac lobe,
 * not representable); below 1e-4 the lobe's peak 1 / (4 pi sigma^2) would exceed 8e6 and
 * float32 cannot resolve its width from unit vectors. Smaller sigmas are raised to this. */
#define LUCENT_MIN_ROUGHNESS 1e-4
