/* Marks the receiver's pixels that the flattened caster covers. Fragments off the receiver's
 * visible surface (its depth in `receiver_depth`, 1 where there is no receiver) and
 * anti-shadows are dropped. */
void main()
{
#ifdef LUCENT_CASTER_ALPHA
  /* Decided before the discards below: the alpha's texture lookups take derivatives. */
  bool alpha_kept = alpha_hashed_keep(material_alpha());
#endif
  bool beyond_light = planar_pass.light.w > 0.5 && v_side >= 1.0;
  if (v_side <= 0.0 || beyond_light) {
    discard;
  }
  float receiver = texelFetch(receiver_depth, ivec2(gl_FragCoord.xy), 0).r;
  if (receiver >= 1.0 || abs(gl_FragCoord.z - receiver) > LUCENT_PLANAR_DEPTH_EPSILON) {
    discard;
  }
#ifdef LUCENT_CASTER_ALPHA
  if (!alpha_kept) {
    discard;
  }
#endif
  out_mask = 1.0;
}
