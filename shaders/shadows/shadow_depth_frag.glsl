/* Linear distance, not window depth: to the light for perspective layers, along the light's
 * axis for orthographic ones, so the lookup's bias is in world units (shadows.glsl). */
void main()
{
#ifdef LUCENT_CASTER_ALPHA
  if (!shadow_alpha_keep(material_alpha())) {
    discard;
  }
#endif
  vec3 d = v_shadow_world - shadow_pass.origin.xyz;
  out_distance = (shadow_pass.origin.w > 0.5) ? length(d) : dot(d, shadow_pass.axis.xyz);
}
