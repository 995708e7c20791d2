/* The light above the bloom's threshold (twin: reference/bloom.py highlights): brightness
 * max(r, g, b), clamped to `maximum` first (0: no clamp), with a quadratic knee of
 * half-width knee * threshold, C1 at both ends, on the chain's canvas (black outside the frame,
 * which lies at frame_offset). bloom_params = (threshold, knee, maximum). */
void main()
{
  ivec2 texel = ivec2(gl_FragCoord.xy) - frame_offset;
  if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, textureSize(frame_color, 0)))) {
    out_color = vec4(0.0);
    return;
  }
  vec4 color = texelFetch(frame_color, texel, 0);
  float b = max_rgb(color.rgb);
  if (bloom_params.z > 0.0) {
    color.rgb *= min(b, bloom_params.z) / max(b, LUCENT_BLOOM_MIN_BRIGHTNESS);
    b = min(b, bloom_params.z);
  }
  float threshold = bloom_params.x;
  float k = bloom_params.y * threshold;
  float soft = clamp(b - threshold + k, 0.0, 2.0 * k);
  soft = soft * soft / max(4.0 * k, LUCENT_BLOOM_MIN_BRIGHTNESS);
  float share = max(soft, b - threshold) / max(b, LUCENT_BLOOM_MIN_BRIGHTNESS);
  out_color = vec4(color.rgb * max(share, 0.0), 0.0);
}
