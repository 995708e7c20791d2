/* McGuire et al. 2012's tiles (twin: reference/motion.py): LUCENT_TILE_MAX, the motion of
 * largest length in each LUCENT_MOTION_TILE-pixel tile of the motion buffer; otherwise the
 * largest of each tile's 3 x 3 neighbours (NeighborMax), which bounds the motion that can
 * reach any pixel of the tile. */
void main()
{
  ivec2 t = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(source, 0);
  vec2 best = vec2(0.0);
#ifdef LUCENT_TILE_MAX
  for (int y = 0; y < LUCENT_MOTION_TILE; y++) {
    for (int x = 0; x < LUCENT_MOTION_TILE; x++) {
      ivec2 p = t * LUCENT_MOTION_TILE + ivec2(x, y);
      if (p.x < size.x && p.y < size.y) {
        vec2 m = texelFetch(source, p, 0).xy;
        best = (dot(m, m) > dot(best, best)) ? m : best;
      }
    }
  }
#else
  for (int y = -1; y <= 1; y++) {
    for (int x = -1; x <= 1; x++) {
      vec2 m = fetch_clamped(source, t + ivec2(x, y)).xy;
      best = (dot(m, m) > dot(best, best)) ? m : best;
    }
  }
#endif
  out_color = vec4(best, 0.0, 0.0);
}
