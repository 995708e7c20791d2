/* Surface vertex stage: world-space position and normal for per-pixel lighting; lighting per
 * vertex for Gouraud and hybrid (thesis 6.4), per triangle for flat (evaluated at the
 * triangle's provoking vertex with the face normal); the camera depth for the depth pass.
 * Corner normals from Blender already encode flat vs smooth faces. */
void main()
{
#ifdef LUCENT_INSTANCED
  /* One of many instances in this draw: its matrices from the instance block. */
  mat4 model_matrix = instance_block.model[gl_InstanceID];
  mat3 normal_matrix = mat3(instance_block.normal_x[gl_InstanceID].xyz,
                            instance_block.normal_y[gl_InstanceID].xyz,
                            instance_block.normal_z[gl_InstanceID].xyz);
#endif
#ifdef LUCENT_CRYPTO_BUFFER
  /* The ids read no normal: no normal matrix, which keeps the push constants within 128 bytes
   * (core/surface/surface_shader.py). */
  mat3 normal_matrix = mat3(1.0);
#endif
  vec4 world = model_matrix * vec4(position, 1.0);
  v_world_position = world.xyz;
  v_normal = normal_matrix * normal;
  v_uv = uv;
#ifdef LUCENT_EXTRA_UV_MAPS
  write_extra_uvs(); /* the material's other UV maps (UV Map nodes), generated */
#endif
#ifdef LUCENT_GRAPH_GENERATED
  v_generated = generated; /* the Texture Coordinate's Generated */
#endif
#ifdef LUCENT_GRAPH_VERTEX_COLOR
  v_color = color; /* the Color Attribute, scene-linear */
#endif
#ifdef LUCENT_GRAPH_OBJECT_POSITION
  v_object_position = position; /* the Texture Coordinate's Object */
#endif
#ifdef LUCENT_TANGENT_ATTRIBUTE
  /* The tangent is a direction on the surface (model matrix, not the normal matrix); a
   * mirroring transform flips the bitangent, as in Blender. */
  float mirrored = (determinant(mat3(model_matrix)) < 0.0) ? -1.0 : 1.0;
  v_tangent = vec4(mat3(model_matrix) * tangent.xyz, tangent.w * mirrored);
#  if defined(LUCENT_NORMAL_MAP_VERTEX_SPACE) && !defined(LUCENT_HOLDOUT)
  {
    vec3 Nv = safe_normalize(v_normal);
    vec3 Tv = safe_normalize(v_tangent.xyz - Nv * dot(Nv, v_tangent.xyz));
    vec3 Bv = v_tangent.w * cross(Nv, Tv);
    write_tangent_space_lights(world.xyz, view_direction(world.xyz), transpose(mat3(Tv, Bv, Nv)));
  }
#  endif
#endif
#if defined(LUCENT_CAMERA_DEPTH) || defined(LUCENT_GEOMETRY_BUFFER)
  v_depth = -(frame_block.view_matrix * world).z;
#endif
#if defined(LUCENT_SHADING_GOURAUD) || defined(LUCENT_SHADING_HYBRID) || \
    defined(LUCENT_SHADING_FLAT)
#  ifdef LUCENT_SHADING_FLAT
  vec3 N = safe_normalize(normal_matrix * face_normal);
#  else
  vec3 N = safe_normalize(v_normal);
#  endif
  vec3 V = view_direction(world.xyz);
  /* No gl_FrontFacing here: light the side that faces the camera, as Cycles does. */
  N = (dot(N, V) < 0.0) ? -N : N;
  vec3 T, B;
  material_tangent_frame(N, T, B);
#  ifdef LUCENT_SHADING_HYBRID
  v_diffuse_light = sum_lights(world.xyz, N, V, T, B, true, false).diffuse;
#  else
  LightSum sum = sum_lights(world.xyz, N, V, T, B, true, true);
  v_diffuse_light = sum.diffuse;
  v_specular_light = sum.specular;
#  endif
#endif
#ifdef LUCENT_VERTEX_HALF_VECTOR
  write_vertex_half_vectors(world.xyz, view_direction(world.xyz));
#endif
  gl_Position = frame_block.view_projection_matrix * world;
}
