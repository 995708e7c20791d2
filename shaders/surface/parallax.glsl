/* Parallax occlusion mapping (thesis 7.1.5; Tatarchuk 2006) of the material's displacement,
 * with Blender's semantics: the surface moved outward along N by material_bump_height (its
 * Displacement node's (Height - Midlevel) x Scale, world units, between LUCENT_PARALLAX_LOW
 * and LUCENT_PARALLAX_HIGH). The view ray through this fragment is marched from the relief's
 * top down to its bottom in LUCENT_PARALLAX_MIN_STEPS (head on) to LUCENT_PARALLAX_MAX_STEPS
 * (grazing) steps, then LUCENT_PARALLAX_SECANT_STEPS secant steps refine the first crossing
 * (Risser 2007). The uv (and object position) the ray covers per unit of its length come from
 * the pixel's derivatives (no tangents needed): uv = M w for an in-plane world offset w, M
 * the pseudo-inverse of dP/d(screen) times d(uv)/d(screen). Float64 twins: addon/reference/
 * parallax.py (pom_hit, relief_shadow, emboss_diffuse_scale). The other techniques of
 * Material > Settings > Surface Mapping (core/surface/parallax_options.py):
 * LUCENT_PARALLAX_OFFSET_LIMITING, plain parallax mapping (thesis 7.1.4): one lookup;
 * LUCENT_PARALLAX_EMBOSS, emboss bump mapping (7.1.1): the surface stays, the height's
 * difference towards each light lights the diffuse. parallax_shadow is the relief's shadow
 * towards a light (shading.glsl shadow_factor multiplies it in), hard or from the light's
 * size. Every image lookup of the displaced uv takes the mesh's uv derivatives (the prelude's
 * parallax_duv_dx / dy, texture_sampling.glsl texture_uv_mip_linear): the displaced uv jumps
 * where the ray passes from one ridge to the next, and its own derivatives would blur a mip
 * seam along every such edge. With LUCENT_PARALLAX_CLIP_UV, fragments whose ray leaves the uv
 * square are dropped (a silhouette); with LUCENT_PARALLAX_DEPTH (Blender 4.5+: a shader may
 * declare a depth write), the displaced point's depth is written. Needs guards.glsl,
 * shading.glsl (view_direction), the light block, the generated material_bump_height and
 * parallax_prelude's lucent_parallax_* offsets. */

#ifdef GPU_FRAGMENT_SHADER /* derivatives */

/* The defaults of Material > Settings (parallax_options.py sets them per material). Shadow
 * steps: 8, not 16, measured on the relief scene with a 256^2 height image: +0.05 points of
 * error against Cycles for 16 % of the frame (docs/SURFACE_DETAIL.md). */
#ifndef LUCENT_PARALLAX_MIN_STEPS
#  define LUCENT_PARALLAX_MIN_STEPS 8
#  define LUCENT_PARALLAX_MAX_STEPS 32
#  define LUCENT_PARALLAX_SECANT_STEPS 3
#  define LUCENT_PARALLAX_SHADOW_STEPS 8
#endif
/* Views closer to the tangent plane than this cosine march as if at it (the ray's length in
 * the relief, height / cos, stays bounded). */
#define LUCENT_PARALLAX_MIN_COS 0.05
/* The self-shadow's edge: lit fades to shadowed as the surface rises this share of the
 * relief's height over the ray to the light (a hard shadow of a small sun, without its steps'
 * stair-steps). */
#define LUCENT_PARALLAX_SHADOW_SOFTNESS 0.02
/* Soft self-shadows: lights whose disc is narrower than this (tan of its angular radius,
 * about 0.1 degree) cast the hard one (the disc's edge would be sharper than the shadow
 * march's steps resolve). */
#define LUCENT_PARALLAX_MIN_SPREAD 0.002

/* What parallax_displace finds once a pixel, for parallax_shadow's marches towards each light:
 * the displaced point's uv and object position (the mesh's), height, the surface's normal
 * and the pixel's derivatives. */
vec2 parallax_hit_uv;
vec3 parallax_hit_object;
float parallax_hit_height;
vec3 parallax_N, parallax_dPdx, parallax_dPdy;
vec4 parallax_gram; /* a, b, c, det of the derivatives' Gram matrix */
vec3 parallax_dobject_dx, parallax_dobject_dy; /* the mesh's object position per pixel */
float parallax_footprint;  /* the pixel's size on the mesh, world units */
bool parallax_clipped = false; /* LUCENT_PARALLAX_CLIP_UV: dropped at the end of main */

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

/* The mesh's frame at this fragment: its normal and the pixel's derivatives (every fragment
 * of the quad takes them, before any branch). */
void parallax_frame(vec3 P, vec3 N)
{
  parallax_N = N;
  parallax_dPdx = dFdx(P);
  parallax_dPdy = dFdy(P);
  float a = dot(parallax_dPdx, parallax_dPdx), b = dot(parallax_dPdx, parallax_dPdy);
  float c = dot(parallax_dPdy, parallax_dPdy);
  parallax_gram = vec4(a, b, c, a * c - b * b);
  parallax_footprint = sqrt(0.5 * (a + c));
  parallax_duv_dx = dFdx(v_uv_mesh);
  parallax_duv_dy = dFdy(v_uv_mesh);
  parallax_height_levels(); /* the height's image levels for this pixel (height_function) */
#ifdef LUCENT_GRAPH_OBJECT_POSITION
  parallax_dobject_dx = dFdx(v_object_position_mesh);
  parallax_dobject_dy = dFdy(v_object_position_mesh);
#else
  parallax_dobject_dx = parallax_dobject_dy = vec3(0.0);
#endif
}

void parallax_displace()
{
  vec3 P = v_world_position;
  vec3 N = gl_FrontFacing ? safe_normalize(v_normal) : -safe_normalize(v_normal);
  vec3 V = view_direction(P);
  parallax_frame(P, N);
  float cos_view = max(dot(N, V), LUCENT_PARALLAX_MIN_COS);
  /* The ray's in-plane step per unit length (it goes along -V): N cos - V. */
  vec3 w = N * dot(N, V) - V;
  vec2 uv_step;
  vec3 object_step;
  parallax_steps(w, uv_step, object_step);
#if defined(LUCENT_PARALLAX_EMBOSS)
  float t = 0.0; /* the surface stays where it is */
#elif defined(LUCENT_PARALLAX_OFFSET_LIMITING)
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
#  ifdef LUCENT_PARALLAX_EARLY_EXIT
  /* The height graph takes no implicit derivatives (variant.py parallax_early_exit): the
   * march stops at its step count or at the first sample under the surface. */
  for (int i = 1; i <= LUCENT_PARALLAX_MAX_STEPS; i++) {
    if (float(i) > count) {
      break;
    }
    float t = t0 + (t1 - t0) * float(i) / count;
    if (parallax_gap(t, cos_view, uv_step, object_step) <= 0.0) {
      below = t;
      break;
    }
    above = t;
  }
#  else
  /* Every sample is read, whatever the pixel's count: an image lookup in the height graph
   * takes derivatives, which need the quad's fragments in step. */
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
#  endif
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
#if defined(LUCENT_PARALLAX_EMBOSS)
  parallax_hit_height = material_bump_height(v_uv_mesh, parallax_hit_object);
#elif defined(LUCENT_PARALLAX_OFFSET_LIMITING)
  parallax_hit_height = -t; /* the height read at the mesh's point */
#else
  parallax_hit_height = -t * cos_view;
#endif
#ifdef LUCENT_PARALLAX_CLIP_UV
  parallax_clipped = any(lessThan(parallax_hit_uv, vec2(0.0))) ||
                     any(greaterThan(parallax_hit_uv, vec2(1.0)));
#endif
#ifdef LUCENT_PARALLAX_DEPTH
  /* The point the ray met, P - t V (t < 0 above the mesh), at this sample's projection. */
  vec4 clip = frame_block.view_projection_matrix * vec4(P - t * V, 1.0);
  gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
#endif
}

/* The share of a disc of unit radius above the line at height x across it (1 below -1, 0
 * above 1): what a light's disc shows over a horizon x of its radii above its centre. */
float disc_fraction_above(float x)
{
  float c = clamp(x, -1.0, 1.0);
  return (acos(c) - c * sqrt(max(1.0 - c * c, 0.0))) / LUCENT_PI;
}

/* The tan of light i's angular radius at P: a sun's own, a sized light's radius over its
 * distance (0: a point). */
float parallax_light_spread(int i, vec3 P)
{
  float size = light_shape(i).z;
  if (int(light_position_kind(i).w) == LIGHT_SUN) {
    return size;
  }
  vec3 d = light_position_kind(i).xyz - P;
  return size / sqrt(max(dot(d, d), LUCENT_MIN_DIST_SQ));
}

/* How much of a light along L, `spread` the tan of its angular radius, the relief lets reach
 * the displaced point (its self-shadow): LUCENT_PARALLAX_SHADOW_STEPS samples from the point
 * towards the light up to the relief's top. Hard: lit unless the surface rises over the ray,
 * the edge softened over LUCENT_PARALLAX_SHADOW_SOFTNESS of the relief's height. Soft: the
 * share of the light's disc above the relief's horizon (the highest elevation of the surface
 * over the ray, as seen from the point). Every sample is read where the height graph's
 * image lookups take derivatives; otherwise the march stops once the light is all hidden. */
float parallax_shadow(vec3 L, float spread)
{
#if defined(LUCENT_PARALLAX_SHADOWS_HARD) || defined(LUCENT_PARALLAX_SHADOWS_SOFT)
  float cos_l = dot(parallax_N, L);
  float rise = max(cos_l, LUCENT_PARALLAX_MIN_COS);
  float sin_l = sqrt(max(1.0 - rise * rise, 0.0));
  vec2 uv_step;
  vec3 object_step;
  parallax_steps(L - parallax_N * cos_l, uv_step, object_step);
  float width = max(LUCENT_PARALLAX_SHADOW_SOFTNESS * (LUCENT_PARALLAX_HIGH - LUCENT_PARALLAX_LOW),
                    LUCENT_MIN_LEN_SQ); /* the hard shadow's edge */
#  ifdef LUCENT_PARALLAX_SHADOWS_SOFT
  bool disc = spread > LUCENT_PARALLAX_MIN_SPREAD;
#  else
  bool disc = false;
#  endif
  /* Up to where the ray leaves the relief's top: the central ray's, or for a disc its lowest
   * ray's (rising by about rise - spread sin), which the relief further on can still hide. */
  float climb = disc ? max(rise - spread * sin_l, LUCENT_PARALLAX_MIN_COS) : rise;
  float t_max = max(LUCENT_PARALLAX_HIGH - parallax_hit_height, 0.0) / climb;
  float above = 0.0;      /* the most the surface rises over the ray */
  float horizon = -1e30;  /* the tan of its highest elevation over the ray */
  for (int j = 1; j <= LUCENT_PARALLAX_SHADOW_STEPS; j++) {
    float t = t_max * float(j) / float(LUCENT_PARALLAX_SHADOW_STEPS);
    float surface = material_bump_height(parallax_hit_uv + t * uv_step,
                                         parallax_hit_object + t * object_step);
    float gap = surface - (parallax_hit_height + t * rise);
    above = max(above, gap);
    /* The surface's point is gap sin across the ray and t + gap cos along it. */
    horizon = max(horizon, gap * sin_l / max(t + gap * rise, LUCENT_MIN_LEN_SQ));
#  ifdef LUCENT_PARALLAX_EARLY_EXIT
    if (disc ? horizon >= spread : above >= width) {
      break; /* all hidden: the rest cannot light it */
    }
#  endif
  }
  if (cos_l <= 0.0) {
    return 1.0; /* the BSDF's cosine has it */
  }
  return disc ? disc_fraction_above(horizon / spread) : 1.0 - smoothstep(0.0, width, above);
#else
  return 1.0;
#endif
}

#ifdef LUCENT_PARALLAX_EMBOSS
/* Emboss bump mapping (thesis 7.1.1), diffuse only: the height here less the height a
 * footprint towards the light, over that footprint, is to first order what a bump adds to
 * N.L (-grad h . L_t); the diffuse light is scaled by (N.L + that) / N.L, the quotient's
 * N.L floored at LUCENT_PARALLAX_MIN_COS (the diffuse term is ~N.L there: the product stays
 * finite and tends to 0 with N.L). The thesis draws it as a half-bright height image plus
 * its shifted inverse, times the vertex lighting; this is that sum, scaled to Blender's
 * heights. */
float parallax_emboss(vec3 L)
{
  float n_dot_l = dot(parallax_N, L);
  vec2 uv_step;
  vec3 object_step;
  parallax_steps(L - parallax_N * n_dot_l, uv_step, object_step);
  float d = parallax_footprint;
  float shifted = material_bump_height(parallax_hit_uv + d * uv_step,
                                       parallax_hit_object + d * object_step);
  float slope = (parallax_hit_height - shifted) / max(d, LUCENT_MIN_LEN_SQ);
  return max(n_dot_l + slope, 0.0) / max(n_dot_l, LUCENT_PARALLAX_MIN_COS);
}
#endif

#endif /* GPU_FRAGMENT_SHADER */
