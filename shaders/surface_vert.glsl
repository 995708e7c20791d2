/* Surface vertex stage: world-space position and normal for per-pixel lighting, and (depth
 * pass only) the camera depth for the Z pass. Corner normals from Blender already encode flat
 * vs smooth faces. */
void main()
{
  vec4 world = model_matrix * vec4(position, 1.0);
  v_world_position = world.xyz;
  v_normal = normal_matrix * normal;
  v_uv = uv;
#ifdef LUCENT_CAMERA_DEPTH
  v_depth = -(frame_block.view_matrix * world).z;
#endif
  gl_Position = frame_block.view_projection_matrix * world;
}
