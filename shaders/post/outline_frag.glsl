/* Outlines (NPR, thesis 5.2; twin: reference/outline.py): a pixel of a surface is on a line
 * where, within the line's reach, the geometry buffer (octahedral view normal, depth, the
 * object: surface_frag.glsl LUCENT_GEOMETRY_BUFFER) changes:
 * - LUCENT_OUTLINE_OBJECTS: another object or the background there, this pixel the nearer;
 * - LUCENT_OUTLINE_DEPTH: the same object's depth (or the background's) off this pixel's
 *   tangent plane by more than outline_params.z of the depth, this pixel the nearer (a fold
 *   hiding itself, a silhouette);
 * - LUCENT_OUTLINE_CREASES: the normals there and here more than the crease angle apart
 *   (cos in outline_params.y).
 * Silhouettes and object lines lie on the nearer side, Width wide; creases straddle the crease,
 * half each side. Coverage clamp(reach + 1 - d, 0, 1) at distance d: the boundary is half a
 * pixel from the nearest pixel across it, and a pixel covers half a pixel either side.
 * outline_params = (width, cos crease angle, depth threshold, 1: orthographic). */

/* A plane seen this edge-on (|N.ray| below this) predicts no depth across it: the depth test
 * then compares the depths themselves. */
#define LUCENT_OUTLINE_MIN_FACING 0.05

vec3 outline_ray(ivec2 p, ivec2 size)
{
  vec2 ndc = (vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0;
  vec4 a = inverse_projection * vec4(ndc, -1.0, 1.0);
  vec3 near = a.xyz / a.w;
  /* Perspective: the ray scaled to depth 1; orthographic: the point on the plane z = 0. */
  return (outline_params.w > 0.5) ? vec3(near.xy, 0.0) : near / -near.z;
}

vec3 outline_point(vec3 ray, float depth)
{
  return (outline_params.w > 0.5) ? vec3(ray.xy, -depth) : ray * depth;
}

/* The depth at ray `ray` of the plane through P with normal N (P's own depth if edge-on). */
float plane_depth(vec3 N, vec3 P, vec3 ray)
{
  if (outline_params.w > 0.5) {
    return (abs(N.z) < LUCENT_OUTLINE_MIN_FACING) ? -P.z :
                                                     -(P.z - dot(N.xy, ray.xy - P.xy) / N.z);
  }
  float facing = dot(N, ray);
  return (abs(facing) < LUCENT_OUTLINE_MIN_FACING) ? -P.z : dot(N, P) / facing;
}

vec3 octahedral_normal(vec2 e)
{
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  float t = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
  return safe_normalize(n);
}

void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(geometry, 0);
  vec4 here = texelFetch(geometry, p, 0);
  float object = here.w;
  if (object < 0.0) {
    out_mask = 0.0; /* the background: lines lie on the surfaces */
    return;
  }
  vec3 N = octahedral_normal(here.xy);
#ifdef LUCENT_OUTLINE_DEPTH
  /* The rays are affine in the pixel (a projection's inverse, then the divide by a depth
   * affine in the pixel too): stepped from this pixel's, not inverted per neighbour. */
  vec3 ray = outline_ray(p, size);
  vec3 ray_dx = outline_ray(p + ivec2(1, 0), size) - ray;
  vec3 ray_dy = outline_ray(p + ivec2(0, 1), size) - ray;
  vec3 P = outline_point(ray, here.z);
#endif
  float width = outline_params.x;
  int reach = int(ceil(width + 1.0));
  float mask = 0.0;
  for (int dy = -reach; dy <= reach; dy++) {
    for (int dx = -reach; dx <= reach; dx++) {
      float d = length(vec2(dx, dy));
      ivec2 q = p + ivec2(dx, dy);
      if (d == 0.0 || d >= width + 1.0 || any(lessThan(q, ivec2(0))) ||
          any(greaterThanEqual(q, size))) {
        continue;
      }
      vec4 there = texelFetch(geometry, q, 0);
      float other = there.w;
      bool nearer = here.z < there.z;
      bool line = false;
#ifdef LUCENT_OUTLINE_OBJECTS
      line = line || (other != object && nearer);
#endif
#ifdef LUCENT_OUTLINE_DEPTH
      float expected = plane_depth(N, P, ray + float(dx) * ray_dx + float(dy) * ray_dy);
      line = line || ((other == object || other < 0.0) && nearer &&
                      abs(there.z - expected) > outline_params.z * here.z);
#endif
      float coverage = clamp(width + 1.0 - d, 0.0, 1.0);
#ifdef LUCENT_OUTLINE_CREASES
      if (!line && other == object && dot(N, octahedral_normal(there.xy)) < outline_params.y) {
        coverage = clamp(0.5 * width + 1.0 - d, 0.0, 1.0);
        line = true;
      }
#endif
      if (line) {
        mask = max(mask, coverage);
      }
    }
  }
  out_mask = mask;
}
