/* Irradiance from Blender's light types at a surface point, in Blender's units.
 * Needs guards.glsl. The light block is filled by addon/core/light_block.py.
 * Conventions: `intensity` is radiant intensity in W/sr (point, spot, and area along its axis)
 * or irradiance in W/m^2 (sun); `axis` is the direction the light shines.
 * Float64 twin: addon/reference/lights.py. */

#define LIGHT_POINT 0
#define LIGHT_SUN 1
#define LIGHT_SPOT 2
#define LIGHT_AREA 3

/* Blender/Cycles spot cone: zero outside the cone, a smoothstep over the blend region measured
 * in cos(angle) from the cone edge. `spot_smooth` = (1 - cos_half) * spot_blend. */
float spot_attenuation(vec3 axis, vec3 to_point, float cos_half, float spot_smooth)
{
  float cos_angle = dot(axis, to_point);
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

LightSample light_sample(int kind, vec3 light_pos, vec3 axis, vec3 intensity, vec4 shape, vec3 P)
{
  LightSample s;
  if (kind == LIGHT_SUN) {
    s.L = -axis;
    s.irradiance = intensity;
    return s;
  }
  vec3 d = light_pos - P;
  float dist_sq = max(dot(d, d), LUCENT_MIN_DIST_SQ);
  s.L = safe_normalize(d);
  float falloff = 1.0 / dist_sq;
  if (kind == LIGHT_SPOT) {
    falloff *= spot_attenuation(axis, -s.L, shape.x, shape.y);
  }
  else if (kind == LIGHT_AREA) {
    /* One-sided Lambertian emitter approximated as a point: I(theta) = I_axis * cos(theta). */
    falloff *= max(dot(axis, -s.L), 0.0);
  }
  s.irradiance = intensity * falloff;
  return s;
}
