/* The gathered depth of field's reach (twin: reference/dof_gather.py): LUCENT_TILE_MAX, the
 * largest |circle of confusion| in each LUCENT_DOF_TILE-pixel tile of the depth; otherwise the
 * largest of each tile's 3 x 3 neighbours, which bounds the circles that can reach any pixel
 * of the tile (tiles as wide as the largest circle allowed). Needs dof_coc (dof_coc.glsl). */
void main()
{
  ivec2 t = ivec2(gl_FragCoord.xy);
  float best = LUCENT_DOF_MIN_COC;
#ifdef LUCENT_TILE_MAX
  ivec2 size = textureSize(source, 0);
  for (int y = 0; y < LUCENT_DOF_TILE; y++) {
    for (int x = 0; x < LUCENT_DOF_TILE; x++) {
      ivec2 p = t * LUCENT_DOF_TILE + ivec2(x, y);
      if (p.x < size.x && p.y < size.y) {
        best = max(best, abs(dof_coc(texelFetch(source, p, 0).r)));
      }
    }
  }
#else
  for (int y = -1; y <= 1; y++) {
    for (int x = -1; x <= 1; x++) {
      best = max(best, fetch_clamped(source, t + ivec2(x, y)).r);
    }
  }
#endif
  out_color = vec4(best, 0.0, 0.0, 0.0);
}
