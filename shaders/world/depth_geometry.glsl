/* A pixel's view-space point and normal from the frame's depth at the pixel centres (the world
 * occlusion's passes). Needs guards.glsl. In: scene_depth, inverse_projection,
 * occlusion_params (y: 1 orthographic). */

/* The view-space position under pixel p (clamped to the frame). */
vec3 occlusion_view_position(ivec2 p, ivec2 size)
{
  p = clamp(p, ivec2(0), size - 1);
  float depth = texelFetch(scene_depth, p, 0).r;
  vec2 ndc = (vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0;
  vec4 v = inverse_projection * vec4(ndc, depth * 2.0 - 1.0, 1.0);
  return v.xyz / v.w;
}

/* The normal of the depth itself at `pixel` (view space, facing V), from the nearer neighbour
 * on each axis (so a silhouette does not bend it). */
vec3 occlusion_view_normal(ivec2 pixel, ivec2 size, vec3 P, vec3 V)
{
  vec3 l = occlusion_view_position(pixel - ivec2(1, 0), size);
  vec3 r = occlusion_view_position(pixel + ivec2(1, 0), size);
  vec3 d = occlusion_view_position(pixel - ivec2(0, 1), size);
  vec3 u = occlusion_view_position(pixel + ivec2(0, 1), size);
  vec3 dx = (abs(r.z - P.z) < abs(P.z - l.z)) ? r - P : P - l;
  vec3 dy = (abs(u.z - P.z) < abs(P.z - d.z)) ? u - P : P - d;
  vec3 N = safe_normalize(cross(dx, dy));
  return (dot(N, V) < 0.0) ? -N : N;
}

/* Whether `pixel` holds a surface; where it does, its view-space point P and the unit
 * direction V towards the eye. */
bool occlusion_surface(ivec2 pixel, ivec2 size, out vec3 P, out vec3 V)
{
  if (texelFetch(scene_depth, pixel, 0).r >= 1.0) {
    return false;
  }
  P = occlusion_view_position(pixel, size);
  V = (occlusion_params.y > 0.5) ? vec3(0.0, 0.0, 1.0) : safe_normalize(-P);
  return true;
}
