/* The motion buffer: the pixels a surface point moves over the shutter (its screen position
 * at the closing minus at the opening) and its camera depth. */
void main()
{
  vec2 open = v_open.xy / v_open.w;
  vec2 close = v_close.xy / v_close.w;
  out_motion = vec4(0.5 * (close - open) * motion_block.size.xy, v_depth, 0.0);
}
