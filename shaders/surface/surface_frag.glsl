/* Surface fragment stage: the material's lighting by every light in the block (per pixel, or
 * interpolated from the vertex stage), plus the world as constant ambient. */
#ifdef LUCENT_MATERIAL_PASSES
/* The material passes the view layer asks for (addon/core/passes.py), beside the colour:
 * Diffuse Direct is the diffuse light per unit of Diffuse Color (0 in a channel of none, as
 * Cycles divides), Glossy Direct the glossy light over Glossy Color, so each light pass times
 * its colour pass is that part of Combined. */
void write_material_passes(vec3 diffuse_color,
                           vec3 emission,
                           vec3 diffuse_light,
                           vec3 glossy_color,
                           vec3 glossy_contribution,
                           float alpha)
{
#  ifdef LUCENT_PASS_DIFFUSE_COLOR
  out_diffuse_color = vec4(diffuse_color, alpha);
#  endif
#  ifdef LUCENT_PASS_EMISSION
  out_emission = vec4(emission, alpha);
#  endif
#  ifdef LUCENT_PASS_DIFFUSE_DIRECT
  out_diffuse_direct = vec4(diffuse_light * vec3(greaterThan(diffuse_color, vec3(0.0))), alpha);
#  endif
#  ifdef LUCENT_PASS_GLOSSY_COLOR
  out_glossy_color = vec4(glossy_color, alpha);
#  endif
#  ifdef LUCENT_PASS_GLOSSY_DIRECT
  bvec3 coloured = greaterThan(glossy_color, vec3(LUCENT_PASS_MIN_COLOR));
  vec3 glossy_light = glossy_contribution / max(glossy_color, vec3(LUCENT_PASS_MIN_COLOR));
  out_glossy_direct = vec4(glossy_light * vec3(coloured), alpha);
#  endif
#  ifdef LUCENT_PASS_SHADOW
  /* EEVEE's Shadow (shadow_math.glsl); alpha 1 marks the pixel written: the background
   * reads 1 (core/passes.py). */
  out_shadow = vec4(vec3(shadow_pass_value(shadow_pass_lit, shadow_pass_unshadowed)), 1.0);
#  endif
}
#endif
#ifdef LUCENT_LIGHT_GROUPS
#  if defined(LUCENT_SHADING_GOURAUD) || defined(LUCENT_SHADING_FLAT) || \
      defined(LUCENT_SHADING_HYBRID)
#    error "per-vertex light has no group sums (light_groups.in_pass_groups)"
#  endif
/* Each group's `radiance`, the colour's expression of the group's share: `group_d` its
 * lights' diffuse light (and the world's where the world is in it), `group_s` their glossy
 * light (and the world's), `group_w` 1 in the world's group (the thesis models' environment
 * reflection), `group_e` 1 in the group of the object's emission. Linear in them as the
 * colour is, so the groups of every light, the world and the emitters sum to it. */
#  define LIGHT_GROUP_OUTPUTS(radiance) \
    { \
      vec3 group_radiance[LUCENT_LIGHT_GROUPS]; \
      for (int g = 0; g < LUCENT_LIGHT_GROUPS; g++) { \
        float group_w = (g == LUCENT_GROUP_WORLD) ? 1.0 : 0.0; \
        float group_e = (g == LUCENT_GROUP_EMISSION) ? 1.0 : 0.0; \
        vec3 group_d = group_diffuse[g] + group_w * world_diffuse; \
        vec3 group_s = group_specular[g] + group_w * world_specular; \
        group_radiance[g] = (radiance); \
      } \
      write_light_groups(group_radiance, alpha); \
    }
#endif
void main()
{
#ifdef LUCENT_PARALLAX
  parallax_displace(); /* every graph below reads the point where the view meets the relief */
#endif
#ifdef LUCENT_GRAPH_GEOMETRY
  /* Fresnel and Layer Weight nodes: the shading normal (the side the camera sees) and V. */
  graph_backfacing = !gl_FrontFacing;
  graph_N = gl_FrontFacing ? safe_normalize(v_normal) : -safe_normalize(v_normal);
  graph_V = view_direction(v_world_position);
#endif
#ifdef LUCENT_ALPHA_HASHED
  /* Decided here, dropped at the end: the graphs' texture lookups take derivatives, which
   * need every fragment of the quad alive until then. */
  bool alpha_kept = alpha_hashed_keep(material_alpha());
#endif
#if defined(LUCENT_CAMERA_DEPTH)
  out_depth = v_depth; /* the Z pass: camera depth at pixel centres, no colour */
#elif defined(LUCENT_GEOMETRY_BUFFER)
  /* The outlines' input (shaders/post/outline_frag.glsl), one texel a pixel: the view-space
   * normal of the side the camera sees (octahedral), the camera depth, the object. */
  vec3 Nw = gl_FrontFacing ? safe_normalize(v_normal) : -safe_normalize(v_normal);
  vec3 Nv = mat3(frame_block.view_matrix) * Nw;
  Nv /= max(abs(Nv.x) + abs(Nv.y) + abs(Nv.z), LUCENT_MIN_LEN_SQ);
  vec2 folded = (1.0 - abs(Nv.yx)) * vec2(Nv.x >= 0.0 ? 1.0 : -1.0, Nv.y >= 0.0 ? 1.0 : -1.0);
  out_geometry = vec4((Nv.z >= 0.0) ? Nv.xy : folded, v_depth, float(object_id));
#elif defined(LUCENT_DATA_BUFFER)
  /* The data passes (addon/core/passes.py), at pixel centres: the world normal of the side the
   * camera sees (Cycles flips a back face's) with the object's Pass Index, the world position
   * with the material's, and no environment. A zero normal is the background. */
  vec3 Nw = gl_FrontFacing ? safe_normalize(v_normal) : -safe_normalize(v_normal);
  out_normal = vec4(Nw, pass_indices.x);
  out_position = vec4(v_world_position, pass_indices.y);
  out_environment = vec4(0.0); /* the world behind is hidden here */
#elif defined(LUCENT_CRYPTO_BUFFER)
  /* One AA sample's Cryptomatte ids (addon/core/cryptomatte.py): the object's, the material's
   * and the asset's name hashes as floats, and a hit (the background stays zero). */
  out_crypto_ids = vec4(crypto_ids, 1.0);
#elif defined(LUCENT_HOLDOUT)
  out_color = vec4(0.0);
#  ifdef LUCENT_LIGHT_GROUPS
  vec3 nothing[LUCENT_LIGHT_GROUPS];
  for (int g = 0; g < LUCENT_LIGHT_GROUPS; g++) {
    nothing[g] = vec3(0.0);
  }
  write_light_groups(nothing, 0.0);
#  endif
#else
#  ifdef LUCENT_BASE_COLOR_GRAPH
  vec3 albedo = material_base_color(); /* the node graph, generated (material_codegen.py) */
#  else
  vec3 albedo = material_block.base_color.rgb;
#  endif
#  ifdef LUCENT_PRINCIPLED
  albedo = max(albedo, vec3(0.0)); /* Cycles' Principled (and the twin's prepare): negative is black */
#  endif
#  if defined(LUCENT_SHADING_GOURAUD) || defined(LUCENT_SHADING_FLAT)
  vec3 diffuse_light = v_diffuse_light;
  vec3 specular_light = v_specular_light;
#  else
  /* Cycles shades the side the camera sees: flip the normal on back faces. */
  vec3 N = safe_normalize(v_normal);
  N = gl_FrontFacing ? N : -N;
  vec3 geometry_N = N; /* before normal and bump mapping */
#    ifdef LUCENT_NORMAL_MAP
  /* The Normal Map node in its space (variant.py _normal_map_defines, normal_map.glsl). */
  vec3 normal_texel = texture_lod_linear_repeat(normal_texture, v_uv, 0.0).rgb;
  vec3 mapped = LUCENT_NORMAL_MAP_MAPPED(normal_texel, material_block.surface_detail.x);
#      ifdef LUCENT_PRINCIPLED
  smooth_normal = N;
#      endif
  N = (dot(mapped, mapped) > 0.0) ? mapped : N;
#    endif
#    if defined(LUCENT_PARALLAX_EMBOSS) && defined(LUCENT_PRINCIPLED) && !defined(LUCENT_NORMAL_MAP)
  smooth_normal = N; /* emboss keeps the normal (its height lights the diffuse, shading.glsl) */
#    endif
#    if defined(LUCENT_BUMP) && !defined(LUCENT_PARALLAX_EMBOSS)
  /* The Bump node: the height at this point and a filter width along each of the pixel's
   * position differentials (as Cycles), the differences scaled back to a whole pixel. */
#      ifdef LUCENT_GRAPH_OBJECT_POSITION
  vec3 bump_at = v_object_position;
#      else
  vec3 bump_at = vec3(0.0);
#      endif
  /* The steps follow the pixel's footprint on the mesh (also under parallax mapping, whose
   * displaced point moves faster than the mesh's across the pixel). */
#      ifdef LUCENT_PARALLAX
  vec2 bump_uv_dx = parallax_duv_dx, bump_uv_dy = parallax_duv_dy;
  vec3 bump_at_dx = parallax_dobject_dx, bump_at_dy = parallax_dobject_dy;
#      else
  vec2 bump_uv_dx = dFdx(v_uv), bump_uv_dy = dFdy(v_uv);
  vec3 bump_at_dx = dFdx(bump_at), bump_at_dy = dFdy(bump_at);
#      endif
  float w = LUCENT_BUMP_FILTER_WIDTH;
  float h_c = material_bump_height(v_uv, bump_at);
  float h_x = material_bump_height(v_uv + w * bump_uv_dx, bump_at + w * bump_at_dx);
  float h_y = material_bump_height(v_uv + w * bump_uv_dy, bump_at + w * bump_at_dy);
  /* In object space (a Displacement node's default, as Cycles' use_object_space), a uniform
   * scale s makes the bump's distance s times longer: the object's scale, det^(1/3). */
  float bump_distance = LUCENT_BUMP_DISTANCE;
  if (LUCENT_BUMP_OBJECT_SPACE) {
    bump_distance *= pow(abs(determinant(mat3(model_matrix))), 1.0 / 3.0);
  }
  vec3 bumped = bump_normal(N,
                            dFdx(v_world_position),
                            dFdy(v_world_position),
                            (h_x - h_c) / w,
                            (h_y - h_c) / w,
                            LUCENT_BUMP_STRENGTH,
                            bump_distance);
#      if defined(LUCENT_PRINCIPLED) && !defined(LUCENT_NORMAL_MAP)
  smooth_normal = N;
#      endif
  N = bumped;
#    endif
#    ifdef LUCENT_DATA_SHADING_NORMAL
  /* The data passes of a normal-mapped or bumped surface (addon/core/passes.py): the normal
   * after its normal map and bump, as Cycles' Normal pass, written at the end. The colour is
   * still shaded (into no target): it keeps every uniform the draw binds in use. */
  vec3 data_N = N;
#    endif
#    ifdef LUCENT_PRINCIPLED
  /* The coat's normal: Cycles connects an unlinked Coat Normal to the smooth shading normal. */
  vec3 coat_N = geometry_N;
#      if defined(LUCENT_COAT_NORMAL_SHADING)
  coat_N = N; /* the output that feeds the BSDF's Normal feeds the coat's too */
#      elif defined(LUCENT_COAT_NORMAL_MAP)
  /* A Normal Map node of its own, on the same UV map (and tangents) as the material's. */
  vec3 coat_mapped = LUCENT_COAT_NORMAL_MAP_MAPPED(
      texture_lod_linear_repeat(coat_normal_texture, v_uv, 0.0).rgb, material_block.surface_detail.y);
  coat_N = (dot(coat_mapped, coat_mapped) > 0.0) ? coat_mapped : geometry_N;
#        if !defined(LUCENT_NORMAL_MAP) && !defined(LUCENT_BUMP)
  smooth_normal = geometry_N;
#        endif
#      endif
#    endif
  vec3 V = view_direction(v_world_position);
#    ifdef LUCENT_NORMAL_MAP_VERTEX_SPACE
  /* Thesis 7.1.3: the view (and, in brdf_light, the first lights) from tangent space,
   * interpolated between the vertices, back through this pixel's frame. */
  {
    vec3 Np = safe_normalize(v_normal);
    vec3 Tp = safe_normalize(v_tangent.xyz - Np * dot(Np, v_tangent.xyz));
    tangent_to_world = mat3(Tp, v_tangent.w * cross(Np, Tp), Np);
    V = tangent_to_world * normalize(v_view_tangent);
  }
#    endif
  vec3 T, B;
  material_tangent_frame(N, T, B);
#    ifdef LUCENT_PRINCIPLED
#      ifdef LUCENT_SPECULAR_NORMAL_CORRECTION
  /* Cycles' Bump Map Correction: the glossy lobes' normal keeps their mirror direction
   * above the triangle (its normal from the position's derivatives, towards the viewer). */
  vec3 Ng = safe_normalize(cross(dFdx(v_world_position), dFdy(v_world_position)));
  Ng = (dot(Ng, V) < 0.0) ? -Ng : Ng;
  principled_specular_N = ensure_valid_specular_reflection(Ng, V, N);
  principled_coat_N = ensure_valid_specular_reflection(Ng, V, coat_N);
#      else
  principled_specular_N = N;
  principled_coat_N = coat_N;
#      endif
  principled_w = principled_layers(N, V, albedo);
#      ifdef LUCENT_PRINCIPLED_ANISOTROPIC
  principled_anisotropic_frame(geometry_N, principled_specular_N);
#      endif
#      ifdef LUCENT_MIX_SHADER
  /* The second BSDF of a Mix or Add Shader, with the first's normal (mixed_closure.py). */
  mix_weight_a = material_mix_weight_a();
  mix_weight_b = material_mix_weight_b();
#        ifdef LUCENT_B_BASE_COLOR_GRAPH
  vec3 albedo_b = max(material_b_base_color(), vec3(0.0));
#        else
  vec3 albedo_b = max(material_b_block.base_color.rgb, vec3(0.0));
#        endif
  principled_b_w = principled_b_layers(N, V, albedo_b);
#        ifdef LUCENT_B_PRINCIPLED_ANISOTROPIC
  principled_b_anisotropic_frame(geometry_N, principled_specular_N);
#        endif
#      endif
#    endif
#    ifdef LUCENT_SHADING_HYBRID
  vec3 diffuse_light = v_diffuse_light;
  vec3 specular_light = sum_lights(v_world_position, N, V, T, B, false, true).specular;
#    else
  LightSum sum = sum_lights(v_world_position, N, V, T, B, true, true);
  vec3 diffuse_light = sum.diffuse;
  vec3 specular_light = sum.specular;
#    endif
#  endif
  /* The world's light on the diffuse part: its irradiance E(N) / pi per unit albedo (a uniform
   * world of radiance A gives A; world_light.glsl), the glossy lobes' by the split sum. */
  vec3 world_specular = vec3(0.0); /* the world's glossy light (Principled) */
#  if defined(LUCENT_WORLD_MAP) || defined(LUCENT_WORLD_CONSTANT)
#    if defined(LUCENT_SHADING_GOURAUD) || defined(LUCENT_SHADING_FLAT)
  vec3 world_N = gl_FrontFacing ? safe_normalize(v_normal) : -safe_normalize(v_normal);
#    else
  vec3 world_N = N;
#    endif
  vec3 world_diffuse = world_irradiance(world_N) / LUCENT_PI;
  /* What nearby geometry leaves of it (the frame's GTAO, occlusion.glsl); the glossy lobes'
   * share by the specular occlusion at the base lobe's roughness. */
  float world_visible = 1.0, world_glossy_visible = 1.0;
#    ifdef LUCENT_WORLD_OCCLUSION
  world_visible = texelFetch(world_occlusion, ivec2(gl_FragCoord.xy), 0).r;
#      ifdef LUCENT_PRINCIPLED
  world_glossy_visible = specular_occlusion(dot(world_N, V), world_visible,
                                            sqrt(principled_w.alpha));
#      endif
#    endif
  world_diffuse *= world_visible;
#    ifdef LUCENT_PRINCIPLED
#      ifdef LUCENT_MIX_SHADER
  world_specular = world_glossy_visible *
                   (mix_weight_a * principled_world(V) + mix_weight_b * principled_b_world(V));
#      else
  world_specular = world_glossy_visible * principled_world(V);
#      endif
  specular_light += world_specular;
#    endif
#  else
  vec3 world_diffuse = vec3(0.0);
#  endif
  vec3 diffuse = albedo * material_block.weights.x * (diffuse_light + world_diffuse);
#  ifdef LUCENT_ALPHA_BLENDED
  /* Cycles clamps the alpha to [0, 1]; the blend state weighs the shade by it. */
  float alpha = clamp(material_alpha(), 0.0, 1.0);
#  else
  float alpha = 1.0;
#  endif
#  ifdef LUCENT_PRINCIPLED
  /* The layers above the base weigh its diffuse part (and the world's) by the view, and
   * the emission is radiance, dimmed by the coat (svm/closure.h). */
#    ifdef LUCENT_MIX_SHADER
  /* Both shaders' diffuse parts see the same (Lambert) light; each its own colour. */
  vec3 irradiance = material_block.weights.x * (diffuse_light + world_diffuse);
  vec3 reflected = mix_weight_a * albedo * principled_w.diffuse +
                   mix_weight_b * albedo_b * principled_b_w.diffuse;
  vec3 emitted = mix_weight_a * principled_w.emission + mix_weight_b * principled_b_w.emission;
  out_color = vec4(irradiance * reflected + specular_light + emitted, alpha);
#      ifdef LUCENT_LIGHT_GROUPS
  LIGHT_GROUP_OUTPUTS(material_block.weights.x * group_d * reflected + group_s + group_e * emitted)
#      endif
#      ifdef LUCENT_MATERIAL_PASSES
  write_material_passes(material_block.weights.x * reflected,
                        emitted,
                        diffuse_light + world_diffuse,
                        mix_weight_a * principled_w.glossy_color +
                            mix_weight_b * principled_b_w.glossy_color,
                        specular_light,
                        alpha);
#      endif
#    else
  out_color = vec4(diffuse * principled_w.diffuse + specular_light + principled_w.emission, alpha);
#      ifdef LUCENT_LIGHT_GROUPS
  LIGHT_GROUP_OUTPUTS(albedo * material_block.weights.x * group_d * principled_w.diffuse + group_s +
                      group_e * principled_w.emission)
#      endif
#      ifdef LUCENT_MATERIAL_PASSES
  /* Diffuse Color: the diffuse closure's weight, as the layers above leave it (Cycles' weight
   * of its diffuse BSDF); Emission: the emitted radiance (core/passes.py). */
  write_material_passes(albedo * material_block.weights.x * principled_w.diffuse,
                        principled_w.emission,
                        diffuse_light + world_diffuse,
                        principled_w.glossy_color,
                        specular_light,
                        alpha);
#      endif
#    endif
#  else
  vec3 specular_weight = material_block.weights.y * material_block.specular_color.rgb;
  vec3 specular = specular_weight * specular_light;
  vec3 environment = vec3(0.0); /* the thesis's environment mapping (the world's group) */
#    if defined(LUCENT_ENVIRONMENT_REFLECT) || defined(LUCENT_ENVIRONMENT_EMBM)
  /* Thesis 7.1.2 (environment_bump.glsl): the world along the mirror direction, by the
   * normal-mapped normal per pixel or EMBM's dU/dV offset of the smooth one's coordinates. */
#      ifdef LUCENT_ENVIRONMENT_EMBM
  vec2 slope = vec2(0.0);
#        ifdef LUCENT_NORMAL_MAP
  slope = material_block.surface_detail.x * (2.0 * normal_texel.rg - 1.0);
#        endif
  vec2 environment_uv = embm_dudv_uv(reflect(-V, geometry_N), slope,
                                     material_block.surface_detail.w);
#      else
  vec2 environment_uv = equirect_uv(reflect(-V, N));
#      endif
  environment = material_block.surface_detail.z * world_radiance_at(environment_uv);
  specular += environment;
#    endif
  out_color = vec4(diffuse + specular, alpha);
#    ifdef LUCENT_LIGHT_GROUPS
  LIGHT_GROUP_OUTPUTS(albedo * material_block.weights.x * group_d + specular_weight * group_s +
                      group_w * environment)
#    endif
#    ifdef LUCENT_MATERIAL_PASSES
  /* The thesis's models: their specular colour and weight are the glossy colour. */
  write_material_passes(albedo * material_block.weights.x,
                        vec3(0.0),
                        diffuse_light + world_diffuse,
                        material_block.weights.y * material_block.specular_color.rgb,
                        specular,
                        alpha);
#    endif
#  endif
#endif
#ifdef LUCENT_DATA_SHADING_NORMAL
  out_normal = vec4(data_N, pass_indices.x);
  out_position = vec4(v_world_position, pass_indices.y);
  out_environment = vec4(0.0);
#endif
#ifdef LUCENT_AOVS
  write_aovs(); /* the frame's shader AOVs, generated (variant.py _aovs_glsl, core/aovs.py) */
#endif
#ifdef LUCENT_ALPHA_HASHED
  if (!alpha_kept) {
    discard;
  }
#endif
#ifdef LUCENT_PARALLAX
  if (parallax_clipped) {
    discard; /* LUCENT_PARALLAX_CLIP_UV: the ray left the uv square (a silhouette) */
  }
#endif
}
