/* Surface vertex stage: world-space position and normal for per-pixel lighting, the camera
 * depth for the Z pass. Corner normals from Blender already encode flat vs smooth faces. */
void main()
{
  vec4 world = model_matrix * vec4(position, 1.0);
  v_world_position = world.xyz;
  v_normal = normal_matrix * normal;
  v_uv = uv;
  v_depth = -(frame_block.view_matrix * world).z;
  gl_Position = frame_block.view_projection_matrix * world;
}
