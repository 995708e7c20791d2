/* Shadow pass: casters seen from the light, into one layer of the shadow atlas. */
void main()
{
#ifdef LUCENT_INSTANCED
  mat4 model_matrix = instance_block.model[gl_InstanceID]; /* one of many casters */
#endif
  vec4 world = model_matrix * vec4(position, 1.0);
  v_shadow_world = world.xyz;
#ifdef LUCENT_CASTER_ALPHA
  v_uv = uv;
#endif
  gl_Position = shadow_pass.view_projection * world;
}
