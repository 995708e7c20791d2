/* One AA sample's colour in the decoupled mode (addon/core/surface/decoupled_plan.py): the
 * shading of the pixel centre, among this pixel's and its 8 neighbours', that saw the surface
 * this sample sees (the same object, then the nearest in depth, facing and distance to where
 * the sample looked), as subpixel reconstruction anti-aliasing (Chajdas et al. 2011). A
 * surface no centre nearby saw (thinner than the pixels) takes this pixel's own shading.
 * The geometry buffers: octahedral view normal (xy), camera depth (z), object (w, -1: none). */
void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(shaded, 0) - 1;
  vec4 seen = texelFetch(sample_geometry, pixel, 0);
  vec2 looked_at = vec2(pixel) + 0.5 + sample_offset;
  vec4 color = texelFetch(shaded, pixel, 0);
  float best = 1.0e30;
  for (int j = -1; j <= 1; j++) {
    for (int i = -1; i <= 1; i++) {
      ivec2 neighbour = clamp(pixel + ivec2(i, j), ivec2(0), last);
      vec4 centre = texelFetch(centre_geometry, neighbour, 0);
      if (centre.w != seen.w) {
        continue; /* another object, or the background where this sample sees one */
      }
      vec2 away = vec2(neighbour) + 0.5 - looked_at;
      float depth_gap = abs(centre.z - seen.z) / max(seen.z, LUCENT_MIN_LEN_SQ);
      float facing_gap = length(centre.xy - seen.xy);
      float score = dot(away, away) + DECOUPLED_DEPTH_WEIGHT * depth_gap +
                    DECOUPLED_FACING_WEIGHT * facing_gap;
      if (score < best) {
        best = score;
        color = texelFetch(shaded, neighbour, 0);
      }
    }
  }
  out_color = color * sample_weight;
}
