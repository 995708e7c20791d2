/* Adds a batch of LUCENT_SAMPLE_COUNT weighted AA samples into the accumulation target
 * (additive blending): one full-screen pass per batch instead of one per sample, since a pass
 * costs about as much as its read-modify-write of the target (2.6 ms at 960x540 on llvmpipe). */
void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = texelFetch(sample_0, p, 0);
#if LUCENT_SAMPLE_COUNT > 1
  sum += texelFetch(sample_1, p, 0);
#endif
#if LUCENT_SAMPLE_COUNT > 2
  sum += texelFetch(sample_2, p, 0);
#endif
#if LUCENT_SAMPLE_COUNT > 3
  sum += texelFetch(sample_3, p, 0);
#endif
#if LUCENT_SAMPLE_COUNT > 4
  sum += texelFetch(sample_4, p, 0);
#endif
#if LUCENT_SAMPLE_COUNT > 5
  sum += texelFetch(sample_5, p, 0);
#endif
#if LUCENT_SAMPLE_COUNT > 6
  sum += texelFetch(sample_6, p, 0);
#endif
#if LUCENT_SAMPLE_COUNT > 7
  sum += texelFetch(sample_7, p, 0);
#endif
  out_color = sum * sample_weight;
}
