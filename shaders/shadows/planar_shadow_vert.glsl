/* Planar projected shadows (Blinn 1988, thesis 7.2.1): a caster flattened onto the receiver's
 * plane n.x + d = 0 from light L (homogeneous: (position, 1) or (-direction, 0)) by
 * M = (P.L) I - L P^T. v_side = (P.x) / (P.L) is the caster point's height over the plane in
 * units of the light's: the shadow is real for 0 < v_side < 1 (point light; > 0 for a sun),
 * otherwise the point is behind the plane or beyond the light (an anti-shadow). */
void main()
{
  vec4 world = model_matrix * vec4(position, 1.0);
  vec4 plane = planar_pass.plane;
  vec4 light = planar_pass.light;
  float p_dot_l = dot(plane, light);
  vec4 flattened = p_dot_l * world - light * dot(plane, world);
  v_side = dot(plane, world) / p_dot_l;
#ifdef LUCENT_CASTER_ALPHA
  v_uv = uv;
#endif
  gl_Position = planar_pass.view_projection * flattened;
}
