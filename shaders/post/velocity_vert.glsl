/* The motion buffer's vertex stage (core/post/motion_pass.py): each vertex where the frame
 * draws it, where it is at the shutter's opening and at its closing (object and camera
 * motion: motion_block's object-to-clip matrices for this draw), and its camera depth. */
void main()
{
  vec4 p = vec4(position, 1.0);
  gl_Position = motion_block.current * p;
  v_open = motion_block.open * p;
  v_close = motion_block.close * p;
  v_depth = dot(motion_block.depth_row, p);
}
