/* The motion buffer: the pixels a surface point moves over the shutter (its screen position
 * at the closing minus at the opening) and its camera depth; or Blender's Vector pass. */
void main()
{
  vec2 open = v_open.xy / v_open.w;
  vec2 close = v_close.xy / v_close.w;
#ifdef LUCENT_VECTOR_PASS
  /* Blender's Vector pass (addon/core/passes.py), open and close a frame before and after: in
   * pixels, y up, where the point was minus where it is, and where it is minus where it will
   * be (Cycles' convention, measured). */
  vec2 here = gl_FragCoord.xy;
  vec2 before = (0.5 * open + 0.5) * motion_block.size.xy;
  vec2 after = (0.5 * close + 0.5) * motion_block.size.xy;
  out_motion = vec4(before - here, here - after);
#else
  out_motion = vec4(0.5 * (close - open) * motion_block.size.xy, v_depth, 0.0);
#endif
}
