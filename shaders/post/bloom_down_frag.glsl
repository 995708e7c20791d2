/* Jimenez's 13-tap downsample to half size (twin: reference/bloom.py downsample13). The output
 * texel X centres on the source corner 2X + 1; the taps are 2 x 2 boxes at that corner +
 * (+-1, +-1) (weight 1/2) and four corner groups of boxes at + {0, 2 dr} x {0, 2 dc} (1/8
 * each). LUCENT_KARIS: each group's mean weighed by 1 / (1 + max(rgb)), normalised (Karis
 * 2014), so one firefly texel cannot light a whole level. */
void main()
{
  ivec2 corner = 2 * ivec2(gl_FragCoord.xy) + 1;
  vec4 inner = 0.25 * (box_at_corner(source, corner + ivec2(-1, -1)) +
                       box_at_corner(source, corner + ivec2(1, -1)) +
                       box_at_corner(source, corner + ivec2(-1, 1)) +
                       box_at_corner(source, corner + ivec2(1, 1)));
  vec4 centre = box_at_corner(source, corner);
#ifdef LUCENT_KARIS
  float w = 0.5 / (1.0 + max_rgb(inner.rgb));
  vec4 sum = w * inner;
  float total = w;
#else
  vec4 sum = 0.5 * inner;
#endif
  for (int dy = -2; dy <= 2; dy += 4) {
    for (int dx = -2; dx <= 2; dx += 4) {
      vec4 group = 0.25 * (centre + box_at_corner(source, corner + ivec2(dx, 0)) +
                           box_at_corner(source, corner + ivec2(0, dy)) +
                           box_at_corner(source, corner + ivec2(dx, dy)));
#ifdef LUCENT_KARIS
      float g = 0.125 / (1.0 + max_rgb(group.rgb));
      sum += g * group;
      total += g;
#else
      sum += 0.125 * group;
#endif
    }
  }
#ifdef LUCENT_KARIS
  out_color = sum / total;
#else
  out_color = sum;
#endif
}
