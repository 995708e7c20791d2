/* One step up the dual chain (twin: reference/bloom.py dual_bloom): this level's downsample
 * plus the tent-filtered upsample of the level below it. */
void main()
{
  out_color = texelFetch(level, ivec2(gl_FragCoord.xy), 0) +
              upsample_tent(coarser, gl_FragCoord.xy, 2.0);
}
