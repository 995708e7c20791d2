/* Shadow volume (and counting-pass scene depth) vertex stage: homogeneous world positions.
 * Volume vertices at infinity have w = 0; with an infinite-far perspective projection
 * (addon/core/shadows/volume_pass.py infinite_far_projection) they land just inside the far plane, at window
 * depth 1 - eps/2, and homogeneous clipping handles the edges that run to them. The scene depth
 * the count is tested against must come from the same view_projection. */
void main()
{
  gl_Position = view_projection * position;
}
