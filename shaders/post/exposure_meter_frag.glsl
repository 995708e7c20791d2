/* The exposure meter (twin: reference/exposure.py block_log_luminance): for each 4 x 4 block
 * of the frame, the sum of log2 of its covered pixels' luminance (Rec. 709 weights, floored
 * at LUCENT_EXPOSURE_MIN_LUMINANCE) and how many there are (alpha > 0: a transparent film's
 * empty pixels are not metered). The blocks' sums give the frame's log average exactly. */

/* Luminance floor of the meter's log2: 2^-20, 20 stops under 1, darker than any pixel a view
 * transform shows, so black pixels weigh as very dark rather than as log2(0) = -inf. */
#define LUCENT_EXPOSURE_MIN_LUMINANCE 9.5367431640625e-07

void main()
{
  ivec2 origin = 4 * ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(frame_color, 0);
  float sum = 0.0, count = 0.0;
  for (int y = 0; y < 4; y++) {
    for (int x = 0; x < 4; x++) {
      ivec2 t = origin + ivec2(x, y);
      if (t.x < size.x && t.y < size.y) {
        vec4 c = texelFetch(frame_color, t, 0);
        if (c.a > 0.0) {
          sum += log2(max(dot(c.rgb, LUCENT_LUMINANCE), LUCENT_EXPOSURE_MIN_LUMINANCE));
          count += 1.0;
        }
      }
    }
  }
  out_meter = vec2(sum, count);
}
