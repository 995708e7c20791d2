/* The world light's occlusion at each pixel, from the frame's depth at the pixel centres: GTAO
 * (Jimenez et al. 2016), the cosine-weighted visibility of the hemisphere about the normal
 * through LUCENT_AO_DIRECTIONS slices, each searched for its two horizons over
 * LUCENT_AO_STEPS depth samples a side within `occlusion_params.x` (the world's AO
 * distance, world units); the slices turn per pixel. Needs guards.glsl, occlusion.glsl and
 * depth_geometry.glsl.
 * In: scene_depth, inverse_projection (the camera's), occlusion_params (x distance, y 1
 * orthographic, z pixels per unit of view-space x at unit depth: half the width times
 * projection[0][0], the same for a tile as for its frame), pixel_origin (the image's first
 * pixel in the whole frame: a tile's). */

void main()
{
  ivec2 size = textureSize(scene_depth, 0);
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 P, V;
  if (!occlusion_surface(pixel, size, P, V)) {
    out_occlusion = 1.0; /* no surface: nothing to occlude */
    return;
  }
  bool orthographic = occlusion_params.y > 0.5;
  vec3 N = occlusion_view_normal(pixel, size, P, V);
  float radius = occlusion_params.x;
  float pixels_per_unit = occlusion_params.z /
                          (orthographic ? 1.0 : max(-P.z, LUCENT_MIN_LEN_SQ));
  float radius_px = min(radius * pixels_per_unit, LUCENT_AO_MAX_PIXELS);
  if (radius_px < 1.0) {
    out_occlusion = 1.0;
    return;
  }
  /* Interleaved gradient noise of the pixel in the whole frame (a tile's origin added). */
  vec2 frame_pixel = gl_FragCoord.xy + pixel_origin;
  float noise = fract(52.9829189 * fract(dot(frame_pixel, vec2(0.06711056, 0.00583715))));
  float turn = noise;
  float jitter = fract(noise * 9.0);
  /* Normalised by the open sky's sum over the same slices: only the integral over every slice
   * angle is exactly 1 (occlusion.glsl), a few slices' mean is not (3.5e-4 off on a convex
   * sphere with 6), and an unoccluded surface must keep all of its world light. */
  float visibility = 0.0, open_sky = 0.0;
  for (int k = 0; k < LUCENT_AO_DIRECTIONS; k++) {
    float phi = LUCENT_PI * (float(k) + turn) / float(LUCENT_AO_DIRECTIONS);
    vec2 dir = vec2(cos(phi), sin(phi));
    /* The slice through V along dir: angles from V, positive towards `side`. */
    vec3 side = safe_normalize(vec3(dir, 0.0) - dot(vec3(dir, 0.0), V) * V);
    vec3 axis = cross(side, V);
    vec3 n_proj = N - axis * dot(N, axis);
    float n_len = length(n_proj);
    float n = atan(dot(n_proj, side), dot(n_proj, V));
    float h[2];
    for (int s = 0; s < 2; s++) {
      float sign_s = (s == 0) ? -1.0 : 1.0;
      float best = -1.0; /* the horizon's cosine from V: -1 is none */
      for (int j = 0; j < LUCENT_AO_STEPS; j++) {
        float t = (float(j) + jitter) / float(LUCENT_AO_STEPS);
        vec2 offset = sign_s * dir * max(t * radius_px, float(j + 1));
        vec3 w = occlusion_view_position(pixel + ivec2(round(offset)), size) - P;
        float dist_sq = dot(w, w);
        float inv_dist = inversesqrt(max(dist_sq, LUCENT_MIN_LEN_SQ));
        /* Occluders fade out towards the distance (quadratically), as Cycles' AO distance;
         * those within LUCENT_AO_TANGENT_BIAS of the tangent plane are the surface itself
         * (the depth buffer's rounding lifts a plane by that much). */
        float falloff = clamp(10.0 * (1.0 - dist_sq / (radius * radius)), 0.0, 1.0);
        if (dot(w, N) * inv_dist > LUCENT_AO_TANGENT_BIAS) {
          best = max(best, mix(-1.0, dot(w, V) * inv_dist, falloff));
        }
      }
      h[s] = sign_s * acos(clamp(best, -1.0, 1.0));
    }
    float h1 = n + max(h[0] - n, -0.5 * LUCENT_PI);
    float h2 = n + min(h[1] - n, 0.5 * LUCENT_PI);
    visibility += n_len * gtao_slice_visibility(h1, h2, n);
    open_sky += n_len * gtao_slice_visibility(n - 0.5 * LUCENT_PI, n + 0.5 * LUCENT_PI, n);
  }
  out_occlusion = (open_sky > 0.0) ? clamp(visibility / open_sky, 0.0, 1.0) : 1.0;
}
