/* The thesis's downsample to 1/16 of the area (7.3.3): the mean of each 4 x 4 block (twin:
 * reference/bloom.py box4). */
void main()
{
  ivec2 origin = 4 * ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 4; y++) {
    for (int x = 0; x < 4; x++) {
      sum += fetch_clamped(source, origin + ivec2(x, y));
    }
  }
  out_color = sum / 16.0;
}
