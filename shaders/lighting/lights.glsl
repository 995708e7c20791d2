/* Irradiance from Blender's light types at a surface point, in Blender's units.
 * Needs guards.glsl. The light block is filled by addon/core/blocks.py (pack_lights).
 * Conventions: `intensity` is radiant intensity in W/sr (point, spot, and area along its axis)
 * or irradiance in W/m^2 (sun); `axis` is the direction the light shines.
 * Float64 twin: addon/reference/lights.py. */

#define LIGHT_POINT 0
#define LIGHT_SUN 1
#define LIGHT_SPOT 2
#define LIGHT_AREA 3

/* Blender/Cycles spot cone: zero outside the cone, a smoothstep over the blend region measured
 * in cos(angle) from the cone edge. `spot_smooth` = (1 - cos_half) * spot_blend. The angle is
 * taken in the light's scaled local frame (`local` = R^T (P - light) / scale), so a spot with a
 * non-uniform object scale has an elliptic cone, as in Cycles. */
float spot_attenuation(vec3 local, float cos_half, float spot_smooth)
{
  float cos_angle = -local.z * inversesqrt(max(dot(local, local), LUCENT_MIN_LEN_SQ));
  if (cos_angle <= cos_half) {
    return 0.0;
  }
  float t = cos_angle - cos_half;
  if (t < spot_smooth && spot_smooth > 0.0) {
    float s = t / spot_smooth;
    return s * s * (3.0 - 2.0 * s);
  }
  return 1.0;
}

/* Direction to the light (unit) and the irradiance it delivers to a surface facing it
 * (normal incidence): the caller multiplies by the BRDF times cos(theta). */
struct LightSample {
  vec3 L;
  vec3 irradiance;
  float solid_angle; /* an area light's |Phi| (area_light_sample.glsl), else 0 */
};

/* `soft_radius_sq` is radius^2 for point/spot lights with Blender's soft falloff (Cycles then
 * lights like a disc of that radius facing the point: 1 / (d^2 + r^2)), else 0.
 * `spot_frame` rows turn P - light into the spot's scaled local frame. */
LightSample light_sample(int kind,
                         vec3 light_pos,
                         vec3 axis,
                         float soft_radius_sq,
                         vec3 intensity,
                         vec4 shape,
                         mat3 spot_frame,
                         vec3 P)
{
  LightSample s;
  s.solid_angle = 0.0;
  if (kind == LIGHT_SUN) {
    s.L = -axis;
    s.irradiance = intensity;
    return s;
  }
  vec3 d = light_pos - P;
  float dist_sq = max(dot(d, d) + soft_radius_sq, LUCENT_MIN_DIST_SQ);
  s.L = safe_normalize(d);
  float falloff = 1.0 / dist_sq;
  if (kind == LIGHT_SPOT) {
    falloff *= spot_attenuation(spot_frame * (-d), shape.x, shape.y);
  }
  else if (kind == LIGHT_AREA) {
    /* An emitter of no size (area_light_sample.glsl integrates the others): a
     * one-sided Lambertian point, I(theta) = I_axis * cos(theta). */
    falloff *= max(dot(axis, -s.L), 0.0);
  }
  s.irradiance = intensity * falloff;
  return s;
}

/* ---- Light size for glossy lobes: a quadrature over the light's disc ---------------------
 * Cycles lights a soft point or spot light as a disc of its radius facing the shaded point
 * (the 1 / (d^2 + r^2) above) and a sun as a cone of its angle. Diffuse light from such a disc
 * above the horizon is exactly the centre's (its irradiance is linear in N), glossy light is
 * not: `count` directions to the disc, on Vogel's spiral (equal areas, successive ones turned
 * by the golden angle) in mirrored pairs, turned and shifted by `jitter` in [0, 1) (each AA
 * sample its own).
 * Float64 twin: addon/reference/lights.py light_disc_direction. */
#define LUCENT_GOLDEN_ANGLE 2.39996322972865332
/* A disc whose angular radius is below this fraction of the narrowest lobe's GGX alpha is
 * lit from its centre: the centre's error grows as (angular radius / alpha)^2, measured
 * ~0.55 % at 0.33 (a 0.25 m light at 8.4 m on gold, docs/MATERIALS.md "Light size"), so
 * ~0.2 % at 0.2; a sun of Blender's default 0.53 degrees on rough materials would otherwise
 * pay the quadrature for nothing. Per pixel here, per frame in core/light_discs.py. */
#define LUCENT_LIGHT_DISC_MIN_RATIO 0.2

/* An orthonormal frame about unit n (Duff et al. 2017, "Building an Orthonormal Basis,
 * Revisited": no division by a vanishing length). */
void orthonormal_frame(vec3 n, out vec3 u, out vec3 v)
{
  float sign_z = (n.z >= 0.0) ? 1.0 : -1.0;
  float a = -1.0 / (sign_z + n.z);
  float b = n.x * n.y * a;
  u = vec3(1.0 + sign_z * n.x * n.x * a, sign_z * b, -sign_z * n.x);
  v = vec3(b, sign_z + n.y * n.y * a, -n.y);
}

/* Direction k of `count` and its weight: the specular light is irradiance (light_sample) times
 * the sum of weight * (f cos) over the directions. A soft disc's weights integrate its
 * radiance exactly in the limit (d (d^2 + r^2) / (count dist_k^3): they sum to 1 as r -> 0);
 * a sun's (tan of its half angle as `radius`) and a hard sphere's are 1 / count. */
vec3 light_disc_direction(
    int kind, vec3 center, vec3 axis, float radius, bool soft, vec3 P, int k, int count, float jitter, out float weight)
{
  /* Antithetic: directions 2j and 2j + 1 are mirrored about the centre (the pattern's mean is
   * the centre, so a lobe's gradient across the disc cancels); an odd count's last is the
   * centre. */
  int pairs = count / 2;
  float t = 0.0;
  vec2 disc = vec2(0.0);
  if (k < 2 * pairs) {
    int j = k / 2;
    t = (float(j) + jitter) / float(pairs);
    float phi = float(j) * LUCENT_GOLDEN_ANGLE + 2.0 * LUCENT_PI * jitter;
    disc = ((k % 2 == 1) ? -1.0 : 1.0) * sqrt(t) * vec2(cos(phi), sin(phi));
  }
  vec3 u, v;
  if (kind == LIGHT_SUN) {
    orthonormal_frame(-axis, u, v);
    weight = 1.0 / float(count);
    return normalize(-axis + radius * (disc.x * u + disc.y * v));
  }
  vec3 d = center - P;
  float dist_sq = max(dot(d, d), LUCENT_MIN_DIST_SQ);
  float dist = sqrt(dist_sq);
  orthonormal_frame(d / dist, u, v);
  vec3 to_point = d + radius * (disc.x * u + disc.y * v);
  float point_sq = dist_sq + radius * radius * t;
  weight = soft ? dist * (dist_sq + radius * radius) / (float(count) * point_sq * sqrt(point_sq)) :
                  1.0 / float(count);
  return to_point * inversesqrt(point_sq);
}
