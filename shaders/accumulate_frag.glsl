/* Adds one weighted AA sample into the accumulation target (additive blending). */
void main()
{
  out_color = texelFetch(sample_color, ivec2(gl_FragCoord.xy), 0) * sample_weight;
}
