/* The Hi-Z pyramid's finest level (addon/core/occlusion_culling.py): the farthest occluder
 * depth over a HIZ_BLOCK x HIZ_BLOCK block of pixels of one AA sample, and over the samples
 * before it (LUCENT_HIZ_FOLD: the running level of the earlier samples). A block past the
 * frame's edge reads the edge pixels again (clamped): the farthest of what is there. */
void main()
{
  ivec2 texel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(occluder_depth, 0) - 1;
  float farthest = 0.0;
  for (int j = 0; j < HIZ_BLOCK; j++) {
    for (int i = 0; i < HIZ_BLOCK; i++) {
      ivec2 pixel = min(texel * HIZ_BLOCK + ivec2(i, j), last);
      farthest = max(farthest, texelFetch(occluder_depth, pixel, 0).r);
    }
  }
#ifdef LUCENT_HIZ_FOLD
  farthest = max(farthest, texelFetch(earlier_samples, texel, 0).r);
#endif
  out_farthest = farthest;
}
