/* Area lights as Cycles integrates them: the irradiance of the emitter's polygon clipped to the
 * receiver's horizon, exact for Lambert (Lambert's edge sum; Arvo 1995, "Applications of
 * Irradiance Tensors"). Needs guards.glsl; no blocks (area_light_sample.glsl reads the
 * light block: an area light's half extents, its local x and y times half its size, and
 * whether it is an ellipse, addon/core/blocks.py pack_lights).
 * Float64 twin and the dense integral it is held to: addon/reference/area_lights.py. */

/* A disk or ellipse is a regular polygon of this many edges scaled to the ellipse's area:
 * against the exact integral (a 1.5 x 1 m ellipse) 0.01 % worst from 15 cm away, 0.5 % worst
 * at 5-15 cm (blend_tests/unit/test_reference_area_lights.py measures it); 32 edges would
 * double the cost of every pixel it lights. */
#define LUCENT_AREA_ELLIPSE_EDGES 16

/* Beyond this many diagonals away, an emitter wholly above the horizon is lit as Lambert's
 * point (A cos cos / d^2, within 0.5 (diagonal / d)^2 = 5e-5 of the integral): there the edge
 * sum's terms, each ~ the edge's angle, cancel to the solid angle ~ their square, and float32
 * keeps only ~ulps * d / size of it (2e-4 measured at 1000 sizes). */
#define LUCENT_AREA_FAR_RATIO 100.0

/* Vertex k of the emitter in units of its half extents, counter-clockwise about its local +z
 * (it shines along -z), so the edge sum points towards the light. */
vec2 area_light_offset(int k, bool ellipse)
{
  if (!ellipse) {
    return vec2((k == 0 || k == 3) ? 1.0 : -1.0, (k < 2) ? 1.0 : -1.0);
  }
  float n = float(LUCENT_AREA_ELLIPSE_EDGES);
  float scale = sqrt(LUCENT_PI / (0.5 * n * sin(2.0 * LUCENT_PI / n)));
  float phi = 2.0 * LUCENT_PI * (float(k) + 0.5) / n;
  return scale * vec2(cos(phi), sin(phi));
}

/* theta (a x b) / |a x b| for the edge from a to b = a + e (theta the angle between them);
 * atan of sine and cosine keeps small angles exact where acos would not; a degenerate edge
 * (a x e = 0) adds nothing. */
vec3 area_edge(vec3 a, vec3 e)
{
  vec3 c = cross(a, e);
  float s = length(c);
  float theta = atan(s, dot(a, a + e));
  return (s > 0.0) ? c * (theta / s) : vec3(0.0);
}

/* The clipped polygon's edge sum, one emitted vertex at a time. Vertices are kept relative to
 * the light's centre and edges are their differences there: P-relative vertices of a small
 * light far away would lose the edge to float32 cancellation (1e-4 of it at 1000 sizes). */
struct AreaPolygon {
  vec3 rel; /* the light's centre from P */
  vec3 total;
  vec3 first;
  vec3 previous;
  bool started;
};

void area_polygon_add(inout AreaPolygon poly, vec3 point)
{
  if (poly.started) {
    poly.total += area_edge(poly.rel + poly.previous, point - poly.previous);
  }
  else {
    poly.first = point;
  }
  poly.previous = point;
  poly.started = true;
}

/* Phi, the vector irradiance per unit radiance of the emitter clipped to the horizon of N:
 * E = L_e * dot(Phi, N), exact for a polygon; 0 where P is behind or in the light's plane. */
vec3 area_vector_irradiance(vec3 P, vec3 N, vec3 center, vec3 half_x, vec3 half_y, bool ellipse)
{
  vec3 rel = center - P;
  if (dot(-rel, cross(half_y, half_x)) <= 0.0) {
    return vec3(0.0);
  }
  float height = dot(rel, N);
  float dist_sq = dot(rel, rel);
  float span = abs(dot(half_x, N)) + abs(dot(half_y, N)); /* its extent across the horizon */
  float diagonal_sq = 4.0 * (dot(half_x, half_x) + dot(half_y, half_y));
  if (height >= span && dist_sq > LUCENT_AREA_FAR_RATIO * LUCENT_AREA_FAR_RATIO * diagonal_sq) {
    /* A cos(theta_l) / d^2 along the centre: cross(half_y, half_x) is the axis times the
     * half extents' product, the area / 4 (a rectangle) or / pi (an ellipse). */
    float shape_area = ellipse ? LUCENT_PI : 4.0;
    return rel * (shape_area * dot(-rel, cross(half_y, half_x)) / (dist_sq * dist_sq));
  }
  int n = ellipse ? LUCENT_AREA_ELLIPSE_EDGES : 4;
  AreaPolygon poly = AreaPolygon(rel, vec3(0.0), vec3(0.0), vec3(0.0), false);
  /* Sutherland-Hodgman against the horizon: each vertex above it, then where the edge
   * crosses it. */
  for (int k = 0; k < n; k++) {
    vec2 oa = area_light_offset(k, ellipse);
    vec2 ob = area_light_offset((k + 1) % n, ellipse);
    vec3 a = oa.x * half_x + oa.y * half_y;
    vec3 b = ob.x * half_x + ob.y * half_y;
    float ha = height + dot(a, N), hb = height + dot(b, N);
    if (ha >= 0.0) {
      area_polygon_add(poly, a);
    }
    if ((ha >= 0.0) != (hb >= 0.0)) {
      area_polygon_add(poly, a + (b - a) * (ha / (ha - hb)));
    }
  }
  if (poly.started) {
    poly.total += area_edge(rel + poly.previous, poly.first - poly.previous);
  }
  return 0.5 * poly.total;
}

/* A point of the emitter for the glossy quadrature: u in [0, 1)^2 uniform over the rectangle,
 * or over the ellipse by the polar map (uniform in area). */
vec3 area_light_point(vec3 center, vec3 half_x, vec3 half_y, bool ellipse, vec2 u)
{
  vec2 o = 2.0 * u - 1.0;
  if (ellipse) {
    float r = sqrt(u.x), phi = 2.0 * LUCENT_PI * u.y;
    o = r * vec2(cos(phi), sin(phi));
  }
  return center + o.x * half_x + o.y * half_y;
}

/* Whether the ray from P along L meets the emitter (from its lit side); writes the distance. */
bool area_light_hit(vec3 P, vec3 L, vec3 center, vec3 half_x, vec3 half_y, vec3 axis, bool ellipse,
                    out float t)
{
  float facing = dot(L, axis);
  t = 0.0;
  if (facing >= 0.0) {
    return false;
  }
  t = dot(center - P, axis) / facing;
  if (t <= 0.0) {
    return false;
  }
  vec3 q = P + t * L - center;
  vec2 local = vec2(dot(q, half_x) / dot(half_x, half_x), dot(q, half_y) / dot(half_y, half_y));
  return ellipse ? dot(local, local) <= 1.0 : all(lessThanEqual(abs(local), vec2(1.0)));
}
