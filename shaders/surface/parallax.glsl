/* Parallax occlusion mapping (thesis 7.1.5; Tatarchuk 2006) of the material's displacement,
 * with Blender's semantics: the surface moved outward along N by material_bump_height (its
 * Displacement node's (Height - Midlevel) x Scale, world units, between LUCENT_PARALLAX_LOW
 * and LUCENT_PARALLAX_HIGH). The view ray through this fragment is marched from the relief's
 * top down to its bottom in LUCENT_PARALLAX_MIN_STEPS (head on) to LUCENT_PARALLAX_MAX_STEPS
 * (grazing) steps, then LUCENT_PARALLAX_SECANT_STEPS secant steps refine the first crossing
 * (Risser 2007). The uv (and object position) the ray covers per unit of its length come from
 * the pixel's derivatives (no tangents needed): uv = M w for an in-plane world offset w, M
 * the pseudo-inverse of dP/d(screen) times d(uv)/d(screen). Float64 twin of the search:
 * addon/reference/parallax.py pom_hit. With LUCENT_PARALLAX_OFFSET_LIMITING, plain parallax
 * mapping (thesis 7.1.4) instead: one lookup. parallax_shadow is the relief's shadow towards a light
 * (shading.glsl shadow_factor multiplies it in). Needs guards.glsl, shading.glsl
 * (view_direction), the generated material_bump_height and parallax_prelude's
 * lucent_parallax_* offsets. */

#ifdef GPU_FRAGMENT_SHADER /* derivatives */

#define LUCENT_PARALLAX_MIN_STEPS 8
#define LUCENT_PARALLAX_MAX_STEPS 32
#define LUCENT_PARALLAX_SECANT_STEPS 3
/* Views closer to the tangent plane than this cosine march as if at it (the ray's length in
 * the relief, height / cos, stays bounded). */
#define LUCENT_PARALLAX_MIN_COS 0.05
#define LUCENT_PARALLAX_SHADOW_STEPS 16
/* The self-shadow's edge: lit fades to shadowed as the surface rises this share of the
 * relief's height over the ray to the light (a hard shadow of a small sun, without its steps'
 * stair-steps). */
#define LUCENT_PARALLAX_SHADOW_SOFTNESS 0.02

/* What parallax_displace finds once a pixel, for parallax_shadow's marches towards each light:
 * the displaced point's uv and object position (the mesh's), height, the surface's normal
 * and the pixel's derivatives. */
vec2 parallax_hit_uv;
vec3 parallax_hit_object;
float parallax_hit_height;
vec3 parallax_N, parallax_dPdx, parallax_dPdy;
vec4 parallax_gram; /* a, b, c, det of the derivatives' Gram matrix */
vec2 parallax_duv_dx, parallax_duv_dy; /* the mesh's uv and object position per pixel */
vec3 parallax_dobject_dx, parallax_dobject_dy;

/* The uv and object position steps of an in-plane world direction w (the pseudo-inverse of
 * the pixel's dP/dscreen times its duv/dscreen). */
void parallax_steps(vec3 w, out vec2 uv_step, out vec3 object_step)
{
  float a = parallax_gram.x, b = parallax_gram.y, c = parallax_gram.z, det = parallax_gram.w;
  float sx = 0.0, sy = 0.0;
  if (det > LUCENT_MIN_LEN_SQ * max(a * c, LUCENT_MIN_LEN_SQ)) {
    float wx = dot(parallax_dPdx, w), wy = dot(parallax_dPdy, w);
    sx = (c * wx - b * wy) / det;
    sy = (a * wy - b * wx) / det;
  }
  uv_step = sx * parallax_duv_dx + sy * parallax_duv_dy;
  object_step = sx * parallax_dobject_dx + sy * parallax_dobject_dy;
}

/* The ray's height over the relief's at distance t along it (> 0: above the surface). Every
 * call reads the height graph, whose image lookups take derivatives: callers call it in
 * uniform control flow. */
float parallax_gap(float t, float cos_view, vec2 uv_step, vec3 object_step)
{
#ifdef LUCENT_GRAPH_OBJECT_POSITION
  vec3 object_at = v_object_position_mesh + t * object_step;
#else
  vec3 object_at = vec3(0.0);
#endif
  return -t * cos_view - material_bump_height(v_uv_mesh + t * uv_step, object_at);
}

void parallax_displace()
{
  vec3 P = v_world_position;
  vec3 N = gl_FrontFacing ? safe_normalize(v_normal) : -safe_normalize(v_normal);
  vec3 V = view_direction(P);
  float cos_view = max(dot(N, V), LUCENT_PARALLAX_MIN_COS);
  /* The ray's in-plane step per unit length (it goes along -V): N cos - V. */
  vec3 w = N * dot(N, V) - V;
  parallax_N = N;
  parallax_dPdx = dFdx(P);
  parallax_dPdy = dFdy(P);
  float a = dot(parallax_dPdx, parallax_dPdx), b = dot(parallax_dPdx, parallax_dPdy);
  float c = dot(parallax_dPdy, parallax_dPdy);
  parallax_gram = vec4(a, b, c, a * c - b * b);
  parallax_duv_dx = dFdx(v_uv_mesh);
  parallax_duv_dy = dFdy(v_uv_mesh);
#ifdef LUCENT_GRAPH_OBJECT_POSITION
  parallax_dobject_dx = dFdx(v_object_position_mesh);
  parallax_dobject_dy = dFdy(v_object_position_mesh);
#else
  parallax_dobject_dx = parallax_dobject_dy = vec3(0.0);
#endif
  vec2 uv_step;
  vec3 object_step;
  parallax_steps(w, uv_step, object_step);
#ifdef LUCENT_PARALLAX_OFFSET_LIMITING
  /* Thesis 7.1.4: the height at the mesh's point, along the view without the 1 / cos (offset
   * limiting: the offset never passes the relief's height). */
  float t = parallax_gap(0.0, cos_view, uv_step, object_step); /* -h: towards the eye */
#else
  float t0 = -LUCENT_PARALLAX_HIGH / cos_view, t1 = -LUCENT_PARALLAX_LOW / cos_view;
  float count = floor(mix(float(LUCENT_PARALLAX_MAX_STEPS),
                          float(LUCENT_PARALLAX_MIN_STEPS),
                          clamp(dot(N, V), 0.0, 1.0)) +
                      0.5);
  float above = t0, below = t1;
  bool found = false;
  for (int i = 1; i <= LUCENT_PARALLAX_MAX_STEPS; i++) {
    float t = t0 + (t1 - t0) * min(float(i) / count, 1.0);
    float g = parallax_gap(t, cos_view, uv_step, object_step);
    bool marching = float(i) <= count && !found;
    if (marching && g <= 0.0) {
      below = t;
      found = true;
    }
    else if (marching) {
      above = t;
    }
  }
  float g_above = parallax_gap(above, cos_view, uv_step, object_step);
  float g_below = parallax_gap(below, cos_view, uv_step, object_step);
  for (int k = 0; k < LUCENT_PARALLAX_SECANT_STEPS; k++) {
    float d = g_above - g_below;
    float m = (abs(d) > 0.0) ? above + (below - above) * g_above / d : above;
    float g = parallax_gap(m, cos_view, uv_step, object_step);
    if (g > 0.0) {
      above = m;
      g_above = g;
    }
    else {
      below = m;
      g_below = g;
    }
  }
  float d = g_above - g_below;
  float t = (abs(d) > 0.0) ? above + (below - above) * g_above / d : above;
#endif
  lucent_parallax_uv = t * uv_step;
#ifdef LUCENT_GRAPH_OBJECT_POSITION
  lucent_parallax_object_position = t * object_step;
#endif
  parallax_hit_uv = v_uv_mesh + t * uv_step;
#ifdef LUCENT_GRAPH_OBJECT_POSITION
  parallax_hit_object = v_object_position_mesh + t * object_step;
#else
  parallax_hit_object = vec3(0.0);
#endif
#ifdef LUCENT_PARALLAX_OFFSET_LIMITING
  parallax_hit_height = -t; /* the height read at the mesh's point */
#else
  parallax_hit_height = -t * cos_view;
#endif
}

/* How much of a light along L the relief lets reach the displaced point (its self-shadow):
 * LUCENT_PARALLAX_SHADOW_STEPS samples from the point towards the light up to the relief's
 * top; lit unless the surface rises over the ray, the shadow's edge softened over
 * LUCENT_PARALLAX_SHADOW_SOFTNESS of the relief's height. Every sample is read (its image
 * lookups take derivatives): no early exit. */
float parallax_shadow(vec3 L)
{
  float cos_l = dot(parallax_N, L);
  float rise = max(cos_l, LUCENT_PARALLAX_MIN_COS);
  vec2 uv_step;
  vec3 object_step;
  parallax_steps(L - parallax_N * cos_l, uv_step, object_step);
  float t_max = max(LUCENT_PARALLAX_HIGH - parallax_hit_height, 0.0) / rise;
  float above = 0.0; /* the most the surface rises over the ray */
  for (int j = 1; j <= LUCENT_PARALLAX_SHADOW_STEPS; j++) {
    float t = t_max * float(j) / float(LUCENT_PARALLAX_SHADOW_STEPS);
    float surface = material_bump_height(parallax_hit_uv + t * uv_step,
                                         parallax_hit_object + t * object_step);
    above = max(above, surface - (parallax_hit_height + t * rise));
  }
  float soft = LUCENT_PARALLAX_SHADOW_SOFTNESS * (LUCENT_PARALLAX_HIGH - LUCENT_PARALLAX_LOW);
  return (cos_l > 0.0) ? 1.0 - smoothstep(0.0, max(soft, LUCENT_MIN_LEN_SQ), above) : 1.0;
}

#endif /* GPU_FRAGMENT_SHADER */
