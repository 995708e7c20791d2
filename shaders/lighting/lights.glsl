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
    /* One-sided Lambertian emitter approximated as a point: I(theta) = I_axis * cos(theta). */
    falloff *= max(dot(axis, -s.L), 0.0);
  }
  s.irradiance = intensity * falloff;
  return s;
}
