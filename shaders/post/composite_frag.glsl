/* The frame's last pass (twins: reference/bloom.py composite_*, reference/exposure.py): the
 * bloom added, the exposure applied, the colour graded; scene-linear still (Blender's view
 * transform follows); the outlines over it. bloom_tint = strength * tint; post_params = (exposure scale, scatter
 * strength, thesis threshold, 1 / the dual chain's length); frame_offset: the frame's place on
 * the dual chain's canvas. */
/* The classic sepia tone (as photo editors' "sepia" filter), rows r', g', b' of the matrix; twin:
 * reference/exposure.py SEPIA. GLSL's mat3 takes columns. */
const mat3 LUCENT_SEPIA = transpose(mat3(0.393, 0.769, 0.189, 0.349, 0.686, 0.168, 0.272, 0.534, 0.131));

void main()
{
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 color = texelFetch(frame_color, texel, 0);
#if defined(LUCENT_BLOOM_DUAL)
  /* The chain's top level, bilinearly (its tent upsamples are done: 25 ms less at 960 x 540). */
  vec3 bloom = bilinear_clamped(bloom_image, 0.5 * (gl_FragCoord.xy + vec2(frame_offset))).rgb *
               post_params.w;
  color.rgb += bloom_tint.rgb * bloom;
#  ifdef LUCENT_BLOOM_SCATTER
  color.rgb -= post_params.y * texelFetch(bloom_highlights, texel + frame_offset, 0).rgb;
#  endif
#elif defined(LUCENT_BLOOM_THESIS)
  vec3 glow = bilinear_clamped(bloom_image, gl_FragCoord.xy / 4.0).rgb;
  color.rgb += bloom_tint.rgb * max(glow - post_params.z, 0.0);
#endif
  color.rgb *= post_params.x;
#if defined(LUCENT_GRADE_GREYSCALE)
  color.rgb = vec3(dot(color.rgb, LUCENT_LUMINANCE));
#elif defined(LUCENT_GRADE_SEPIA)
  color.rgb = LUCENT_SEPIA * color.rgb;
#elif defined(LUCENT_GRADE_LUT)
  color.rgb = grade_lut(grade_lut_image, color.rgb);
#endif
#ifdef LUCENT_OUTLINE
  /* The lines over the finished colour, their own colour unexposed (outline_frag.glsl). */
  color.rgb = mix(color.rgb, outline_color.rgb, texelFetch(outline_mask, texel, 0).r);
#endif
  out_color = color;
}
