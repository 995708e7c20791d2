/* The thesis's 7 x 7 binomial Gaussian (twin: reference/bloom.py gauss7_*): LUCENT_BLUR_2D
 * takes the 49 taps in one pass; otherwise 7 taps along LUCENT_BLUR_AXIS (two passes, equal: the
 * kernel is the outer product of its 1D weights 1 6 15 20 15 6 1 / 64). */
const float GAUSS7[7] = float[7](1.0, 6.0, 15.0, 20.0, 15.0, 6.0, 1.0);

void main()
{
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
#ifdef LUCENT_BLUR_2D
  for (int i = 0; i < 7; i++) {
    for (int j = 0; j < 7; j++) {
      sum += (GAUSS7[i] * GAUSS7[j]) * fetch_clamped(source, texel + ivec2(j - 3, i - 3));
    }
  }
  out_color = sum / 4096.0;
#else
  for (int k = 0; k < 7; k++) {
    sum += GAUSS7[k] * fetch_clamped(source, texel + (k - 3) * LUCENT_BLUR_AXIS);
  }
  out_color = sum / 64.0;
#endif
}
