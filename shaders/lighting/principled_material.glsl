/* The Principled BSDF of one material: the view-dependent layer weights once per pixel
 * (principled_layers), then the lobes per light (principled_specular), from the constants
 * and lookup rows addon/core/blocks.py packs (addon/reference/principled.py prepare/layers).
 * Lobes a material does not use are compiled out (LUCENT_PRINCIPLED_SHEEN / _COAT / _METAL /
 * _SPECULAR, or _GLOSSY alone for a Glossy BSDF; _ANISOTROPIC stretches the metal and
 * specular lobes). Needs principled.glsl, the material block and the generated graph functions
 * (with LUCENT_PRINCIPLED_TABLES, the table samplers and ggx_eavg_at); sheen.glsl with
 * LUCENT_PRINCIPLED_SHEEN. */

struct PrincipledLayers {
  vec3 sheen;    /* the sheen's closure weight times its albedo (sheen.glsl) */
  vec3 glossy;   /* a Glossy BSDF's colour times its energy compensation */
  vec3 coat;     /* each lobe's closure weight times its energy compensation */
  vec3 metal;
  vec3 specular;
  vec3 diffuse;  /* times the base colour */
  vec3 emission; /* radiance */
  vec3 metal_f0;
  vec3 metal_b;
  float alpha; /* GGX alpha of the metal and specular lobes (per pixel with a graph) */
  float eta;    /* the dielectric's (per pixel where a graph sets IOR, level or tint) */
  float f0_eta;
  vec3 f0t;
  float coat_alpha; /* the coat's (per pixel where a graph sets its roughness or IOR) */
  float coat_ior;
  vec2 sheen_ab; /* the sheen LTC's a, b at this view, in the frame (sheen_T, sheen_B, sheen_N) */
  vec3 sheen_N;  /* Cycles: N mixed towards the coat's normal by the coat weight */
  vec3 sheen_T;
  vec3 sheen_B;
  vec2 alpha_xy; /* anisotropic: alpha along aniso_X, aniso_Y (principled_anisotropic_frame) */
  vec3 aniso_X;
  vec3 aniso_Y;
  float oren_nayar_sigma; /* Diffuse Roughness: Cycles' Oren-Nayar at this view */
  vec3 oren_nayar_ms;
  /* The split sum's second factor of each glossy lobe: its closure weight times its albedo
   * at this view (principled_world). */
  vec3 env_coat;
  vec3 env_metal;
  vec3 env_spec;
  vec3 env_glossy;
  /* The Glossy Color pass: each glossy lobe's closure weight (with Multiscatter GGX's
   * E + Fms (1 - E)) times Cycles' albedo estimate of its Fresnel
   * (bsdf_microfacet_estimate_albedo: mix(F0, 1, s); docs/PASSES.md): its env_ term. */
  vec3 glossy_color;
};

/* Set by the fragment stage before sum_lights (the layers depend on the view only). */
PrincipledLayers principled_w;

/* Table rows in material_block.principled_lut: x E, y coat E (32 nodes), z s, w coat s (16). */
float principled_lut(float mu, int component, int nodes)
{
  float x = clamp(mu, 0.0, 1.0) * float(nodes - 1);
  int i = min(int(x), nodes - 1);
  int j = min(i + 1, nodes - 1);
  return lut_mix(material_block.principled_lut[i][component],
                 material_block.principled_lut[j][component],
                 x - float(i));
}

/* The Principled inputs a graph may set per pixel (LUCENT_GRAPH_<NAME>, generated
 * material_<name>(), clamped as Cycles' svm_node_closure_bsdf clamps them), else the
 * material's constants. */
#if defined(LUCENT_GRAPH_COAT_WEIGHT) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_COAT_WEIGHT max(material_coat_weight(), 0.0)
#else
#  define PRINCIPLED_COAT_WEIGHT material_block.principled_coat.x
#endif
#if defined(LUCENT_GRAPH_COAT_TINT) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_COAT_TINT max(material_coat_tint(), vec3(0.0))
#else
#  define PRINCIPLED_COAT_TINT material_block.principled_coat_tint.rgb
#endif
#if defined(LUCENT_GRAPH_TRANSMISSION) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_TRANSMISSION clamp(material_transmission(), 0.0, 1.0)
#else
#  define PRINCIPLED_TRANSMISSION material_block.principled_spec_fss.w
#endif
#if defined(LUCENT_GRAPH_EMISSION_STRENGTH) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_EMISSION_STRENGTH material_emission_strength()
#else
#  define PRINCIPLED_EMISSION_STRENGTH material_block.principled_emission.w
#endif

#if defined(LUCENT_GRAPH_SHEEN_WEIGHT) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_SHEEN_WEIGHT max(material_sheen_weight(), 0.0)
#else
#  define PRINCIPLED_SHEEN_WEIGHT material_block.principled_sheen.x
#endif
#if defined(LUCENT_GRAPH_SHEEN_ROUGHNESS) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_SHEEN_ROUGHNESS clamp(material_sheen_roughness(), 0.0, 1.0)
#else
#  define PRINCIPLED_SHEEN_ROUGHNESS material_block.principled_sheen.y
#endif
#if defined(LUCENT_GRAPH_SHEEN_TINT) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_SHEEN_TINT max(material_sheen_tint(), vec3(0.0))
#else
#  define PRINCIPLED_SHEEN_TINT material_block.principled_sheen_tint.rgb
#endif
#if defined(LUCENT_GRAPH_ANISOTROPIC) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_ANISOTROPIC clamp(material_anisotropic(), 0.0, 1.0)
#else
#  define PRINCIPLED_ANISOTROPIC material_block.principled_aniso.x
#endif
#if defined(LUCENT_GRAPH_ANISOTROPIC_ROTATION) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_ANISOTROPIC_ROTATION material_anisotropic_rotation()
#else
#  define PRINCIPLED_ANISOTROPIC_ROTATION material_block.principled_aniso.y
#endif

#if defined(LUCENT_GRAPH_IOR) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_IOR material_ior()
#else
#  define PRINCIPLED_IOR material_block.principled_inputs.x
#endif
#if defined(LUCENT_GRAPH_SPECULAR_IOR_LEVEL) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_SPECULAR_IOR_LEVEL material_specular_ior_level()
#else
#  define PRINCIPLED_SPECULAR_IOR_LEVEL material_block.principled_inputs.y
#endif
#if defined(LUCENT_GRAPH_SPECULAR_TINT) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_SPECULAR_TINT max(material_specular_tint(), vec3(0.0))
#else
#  define PRINCIPLED_SPECULAR_TINT material_block.principled_metal_tint.rgb
#endif
#if defined(LUCENT_GRAPH_COAT_ROUGHNESS) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_COAT_ROUGHNESS clamp(material_coat_roughness(), 0.0, 1.0)
#else
#  define PRINCIPLED_COAT_ROUGHNESS material_block.principled_inputs.z
#endif
#if defined(LUCENT_GRAPH_COAT_IOR) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_COAT_IOR max(material_coat_ior(), 1.0)
#else
#  define PRINCIPLED_COAT_IOR material_block.principled_coat.z
#endif
#if defined(GPU_FRAGMENT_SHADER) && \
    (defined(LUCENT_GRAPH_IOR) || defined(LUCENT_GRAPH_SPECULAR_IOR_LEVEL) || \
     defined(LUCENT_GRAPH_SPECULAR_TINT))
#  define PRINCIPLED_DIELECTRIC_PER_PIXEL
#endif
#if defined(GPU_FRAGMENT_SHADER) && \
    (defined(LUCENT_GRAPH_COAT_ROUGHNESS) || defined(LUCENT_GRAPH_COAT_IOR))
#  define PRINCIPLED_COAT_PER_PIXEL
#endif

#if defined(LUCENT_GRAPH_DIFFUSE_ROUGHNESS) && defined(GPU_FRAGMENT_SHADER)
#  define PRINCIPLED_DIFFUSE_ROUGHNESS clamp(material_diffuse_roughness(), 0.0, 1.0)
#else
#  define PRINCIPLED_DIFFUSE_ROUGHNESS material_block.principled_aniso.z
#endif

#if defined(LUCENT_PRINCIPLED_ANISOTROPIC) && defined(GPU_FRAGMENT_SHADER)
/* The anisotropic lobes' frame at this pixel (principled.glsl principled_tangent): Cycles'
 * Tangent node radial about the object's Z (its default), X or Y axis from the Generated
 * coordinate through the normal matrix (svm_node_tangent), or a UV map's tangent
 * (LUCENT_ANISOTROPIC_TANGENT 0 Z, 1 X, 2 Y, 3 UV map); smooth_N before normal mapping. */
void principled_anisotropic_frame(vec3 smooth_N, vec3 N)
{
  vec3 g = v_generated - 0.5;
#  if LUCENT_ANISOTROPIC_TANGENT == 3
  vec3 radial = v_tangent.xyz;
#  elif LUCENT_ANISOTROPIC_TANGENT == 1
  vec3 radial = normal_matrix * vec3(0.0, -g.z, g.y);
#  elif LUCENT_ANISOTROPIC_TANGENT == 2
  vec3 radial = normal_matrix * vec3(-g.z, 0.0, g.x);
#  else
  vec3 radial = normal_matrix * vec3(-g.y, g.x, 0.0);
#  endif
  principled_tangent(
      smooth_N, N, radial, PRINCIPLED_ANISOTROPIC_ROTATION, principled_w.aniso_X, principled_w.aniso_Y);
}
#endif

PrincipledLayers principled_layers(vec3 N, vec3 V, vec3 base)
{
  PrincipledLayers w;
  /* The glossy lobes' tables and layering at their own normal (principled_specular_N). */
  float mu = clamp(dot(principled_specular_N, V), 0.0, 1.0);
  vec3 weight = vec3(1.0);
  w.sheen = vec3(0.0);
  w.glossy = vec3(0.0);
  w.coat = vec3(0.0);
  w.metal = vec3(0.0);
  w.specular = vec3(0.0);
  w.env_coat = w.env_metal = w.env_spec = w.env_glossy = vec3(0.0);
  w.glossy_color = vec3(0.0);
#ifdef LUCENT_PRINCIPLED_SHEEN
  {
    /* The first layer; its normal N mixed towards the coat's by the coat weight. */
    w.sheen_N = safe_normalize(mix(N, principled_coat_N, clamp(PRINCIPLED_COAT_WEIGHT, 0.0, 1.0)));
    vec3 ltc = sheen_ltc(dot(w.sheen_N, V), PRINCIPLED_SHEEN_ROUGHNESS);
    vec3 tinted = PRINCIPLED_SHEEN_WEIGHT * PRINCIPLED_SHEEN_TINT * ltc.z;
    w.sheen = tinted;
    w.sheen_ab = ltc.xy;
    sheen_frame(w.sheen_N, V, w.sheen_T, w.sheen_B);
    weight *= clamp(1.0 - max(tinted.r, max(tinted.g, tinted.b)), 0.0, 1.0);
  }
#endif
#ifdef LUCENT_PRINCIPLED_COAT
  {
    float coat_weight = PRINCIPLED_COAT_WEIGHT;
    float mu = clamp(dot(principled_coat_N, V), 0.0, 1.0); /* the coat's own normal */
#  ifdef PRINCIPLED_COAT_PER_PIXEL
    /* Cycles' whole tables at this pixel's coat roughness and IOR. */
    float coat_rough = PRINCIPLED_COAT_ROUGHNESS;
    float coat_ior = PRINCIPLED_COAT_IOR;
    w.coat_alpha = coat_rough * coat_rough;
    float f0 = f0_from_ior(coat_ior);
    float e = max(ggx_e_at(principled_ggx_e, coat_rough, mu), 1e-7);
    float lobe = multiscatter_lobe(
        vec3(fresnel_dielectric_fss(coat_ior)), e, ggx_eavg_at(coat_rough)).x;
    float coat_s = s_ior_at(principled_s_ior, coat_rough, mu, sqrt(sqrt(f0)));
#  else
    float coat_ior = material_block.principled_coat.z;
    w.coat_alpha = material_block.principled_coat.y;
    float f0 = material_block.principled_coat_fss.z;
    float e = max(principled_lut(mu, 1, 32), 1e-7);
    float lobe = multiscatter_lobe(vec3(material_block.principled_coat_fss.x), e,
                                   material_block.principled_coat_fss.y).x;
    float coat_s = principled_lut(mu, 3, 16);
#  endif
    w.coat_ior = coat_ior;
    w.coat = coat_weight * weight * lobe;
    float albedo = coat_weight * lobe * e * (f0 + (1.0 - f0) * coat_s);
    w.env_coat = weight * albedo;
    w.glossy_color += w.env_coat; /* Cycles 4.5+ (4.2: the smooth Fresnel at this view) */
    weight *= clamp(1.0 - albedo, 0.0, 1.0);
    float cos_nt = sqrt(max(1.0 - (1.0 - mu * mu) / (coat_ior * coat_ior), 1e-12));
    vec3 tinted = pow(PRINCIPLED_COAT_TINT, vec3(1.0 / cos_nt));
    weight *= 1.0 + (tinted - 1.0) * coat_weight;
  }
#endif
#if defined(LUCENT_EMISSION_GRAPH) && defined(GPU_FRAGMENT_SHADER)
  w.emission = material_emission_color() * PRINCIPLED_EMISSION_STRENGTH * weight;
#else
  w.emission = material_block.principled_emission.rgb * weight;
#endif
#ifdef PRINCIPLED_DIELECTRIC_PER_PIXEL
  vec3 spec_fss;
  principled_dielectric(
      PRINCIPLED_IOR, PRINCIPLED_SPECULAR_IOR_LEVEL, PRINCIPLED_SPECULAR_TINT, w.eta, w.f0_eta, w.f0t, spec_fss);
#else
  w.eta = material_block.principled.z;
  w.f0_eta = material_block.principled.w;
  w.f0t = material_block.principled_f0t.rgb;
  vec3 spec_fss = material_block.principled_spec_fss.rgb;
#endif
#if defined(LUCENT_PRINCIPLED_TABLES) && defined(GPU_FRAGMENT_SHADER)
  /* A graph sets the roughness or the IOR: Cycles' whole tables, read at this pixel's. */
#  ifdef LUCENT_ROUGHNESS_GRAPH
  float rough = clamp(material_roughness(), 0.0, 1.0);
#  else
  float rough = material_block.principled_aniso.w;
#  endif
  w.alpha = min(rough * rough, 1.0);
  float e = max(ggx_e_at(principled_ggx_e, rough, mu), 1e-7);
  float e_avg = ggx_eavg_at(rough);
  float s_spec = s_ior_at(principled_s_ior, rough, mu, sqrt(sqrt(w.f0_eta)));
#else
  w.alpha = material_block.principled.y;
  float e = max(principled_lut(mu, 0, 32), 1e-7);
  float e_avg = material_block.principled_f0t.w;
  float s_spec = principled_lut(mu, 2, 16);
#endif
#ifdef LUCENT_PRINCIPLED_ANISOTROPIC
  w.alpha_xy = anisotropic_alphas(w.alpha, PRINCIPLED_ANISOTROPIC);
#endif
#ifdef LUCENT_PRINCIPLED_GLOSSY
  /* A Glossy BSDF: the colour is the closure weight, the Fresnel constant; Multiscatter GGX
   * compensates with Fss = the colour. It is the whole closure stack. */
  w.glossy = base * ((material_block.principled_inputs.w > 0.5) ?
                         multiscatter_lobe(base, e, e_avg) :
                         vec3(1.0));
  w.env_glossy = w.glossy * e;
  /* A constant Fresnel: its estimate is 1; Multiscatter GGX's weight holds E + Fms (1 - E)
   * (microfacet_ggx_preserve_energy), plain GGX's none. */
  w.glossy_color += (material_block.principled_inputs.w > 0.5) ? w.env_glossy : w.glossy;
  weight = vec3(0.0);
#endif
#if defined(LUCENT_METALLIC_GRAPH) && defined(GPU_FRAGMENT_SHADER)
  float metallic = clamp(material_metallic(), 0.0, 1.0);
#else
  float metallic = material_block.principled.x;
#endif
#ifdef LUCENT_PRINCIPLED_METAL
  {
    vec3 f0 = min(base, vec3(1.0));
    vec3 tint = min(PRINCIPLED_SPECULAR_TINT, vec3(1.0));
    const float f = 6.0 / 7.0;
    const float f5 = f * f * f * f * f;
    vec3 b = (f0 + (1.0 - f0) * f5) * (7.0 / (f5 * f)) * (1.0 - tint);
    b = mix(b, vec3(0.0), vec3(equal(tint, vec3(1.0))));
    vec3 fss = f0 + (1.0 - f0) / 21.0 - b / 126.0;
    w.metal = metallic * weight * multiscatter_lobe(fss, e, e_avg);
    w.metal_f0 = f0;
    w.metal_b = b;
#  if (defined(LUCENT_WORLD_MAP) || defined(LUCENT_WORLD_CONSTANT) || \
       defined(LUCENT_GLOSSY_COLOR)) && \
      defined(GPU_FRAGMENT_SHADER)
    float s5 = table_bilinear(principled_metal_st, 0, 32, 32, sqrt(w.alpha), mu);
#    if defined(LUCENT_WORLD_MAP) || defined(LUCENT_WORLD_CONSTANT)
    /* F82-tint's albedo: E (F0 + (1 - F0) s - b t), s and t the lobe's means of Schlick's
     * and the edge tint's weights (reference/world_light.py metal_albedo_tables). */
    float t6 = table_bilinear(principled_metal_st, 32, 32, 32, sqrt(w.alpha), mu);
    w.env_metal = w.metal * e * max(f0 + (1.0 - f0) * s5 - b * t6, vec3(0.0));
#    endif
    /* Cycles' estimate of F82-tint leaves out its edge tint b (a TODO there). */
    w.glossy_color += w.metal * e * (f0 + (1.0 - f0) * s5);
#  endif
    weight *= 1.0 - metallic;
  }
#endif
  /* Transmission: the glass closure reflects as the dielectric does (reference/principled.py
   * layers: the same lobe over both), and lights nothing below. */
  vec3 covered = weight;
  weight *= 1.0 - PRINCIPLED_TRANSMISSION;
#ifdef LUCENT_PRINCIPLED_SPECULAR
  {
    vec3 lobe = multiscatter_lobe(spec_fss, e, e_avg);
    w.specular = covered * lobe;
    vec3 albedo = lobe * e * (w.f0t + (1.0 - w.f0t) * s_spec);
    w.env_spec = covered * albedo;
    w.glossy_color += w.env_spec;
    weight *= clamp(1.0 - max(albedo.r, max(albedo.g, albedo.b)), 0.0, 1.0);
  }
#endif
  w.diffuse = weight;
#ifdef LUCENT_PRINCIPLED_ROUGH_DIFFUSE
  w.oren_nayar_sigma = PRINCIPLED_DIFFUSE_ROUGHNESS;
  w.oren_nayar_ms = oren_nayar_multiscatter(base, w.oren_nayar_sigma, dot(N, V));
#endif
  return w;
}

/* The diffuse part's f * cos per unit albedo and weight: Lambert, or Cycles' Oren-Nayar where
 * the material has a Diffuse Roughness. */
#ifdef LUCENT_PRINCIPLED_ROUGH_DIFFUSE
vec3 principled_diffuse(vec3 N, vec3 L, vec3 V)
{
  return oren_nayar_cos(N, L, V, principled_w.oren_nayar_sigma, principled_w.oren_nayar_ms);
}
#else
float principled_diffuse(vec3 N, vec3 L, vec3 V)
{
  return max(dot(N, L), 0.0) / LUCENT_PI;
}
#endif

/* Cycles' bump shadowing term of a lobe of normal lobe_N (normal_map.glsl), where a normal
 * map or bump tilts the normals; `diffuse` for the sheen, which Cycles counts as diffuse. */
#if defined(LUCENT_NORMAL_MAP) || defined(LUCENT_BUMP) || defined(LUCENT_COAT_NORMAL_MAP)
#  define PRINCIPLED_BUMP_TERM(lobe_N, L, diffuse) \
    bump_shadowing_term(smooth_normal, lobe_N, L, diffuse)
#else
#  define PRINCIPLED_BUMP_TERM(lobe_N, L, diffuse) 1.0
#endif

/* The coat, metal and dielectric specular lobes for light from L, per unit irradiance. */
vec3 principled_specular(vec3 N, vec3 L, vec3 V)
{
  vec3 sum = vec3(0.0);
  float cos_hv;
#ifdef LUCENT_PRINCIPLED_SHEEN
  sum += principled_w.sheen * PRINCIPLED_BUMP_TERM(principled_w.sheen_N, L, true) *
         sheen_lobe(principled_w.sheen_N, principled_w.sheen_T, principled_w.sheen_B, L,
                    principled_w.sheen_ab.x, principled_w.sheen_ab.y);
#endif
#ifdef LUCENT_PRINCIPLED_COAT
  float coat_ss = ggx_single_scatter(principled_coat_N, L, V, principled_w.coat_alpha, cos_hv);
  sum += principled_w.coat * coat_ss * fresnel_dielectric(cos_hv, principled_w.coat_ior) *
         PRINCIPLED_BUMP_TERM(principled_coat_N, L, false);
#endif
#ifdef LUCENT_PRINCIPLED_ANISOTROPIC
  float ss = ggx_single_scatter_aniso(principled_specular_N,
                                      principled_w.aniso_X,
                                      principled_w.aniso_Y,
                                      L,
                                      V,
                                      principled_w.alpha_xy,
                                      cos_hv);
#else
  float ss = ggx_single_scatter(principled_specular_N, L, V, principled_w.alpha, cos_hv);
#endif
  ss *= PRINCIPLED_BUMP_TERM(principled_specular_N, L, false);
#ifdef LUCENT_PRINCIPLED_GLOSSY
  sum += principled_w.glossy * ss;
#endif
#ifdef LUCENT_PRINCIPLED_METAL
  sum += principled_w.metal * ss * fresnel_f82(cos_hv, principled_w.metal_f0, principled_w.metal_b);
#endif
#ifdef LUCENT_PRINCIPLED_SPECULAR
  float f0_eta = principled_w.f0_eta;
  float s = clamp((fresnel_dielectric(cos_hv, principled_w.eta) - f0_eta) / (1.0 - f0_eta), 0.0, 1.0);
  sum += principled_w.specular * ss * (principled_w.f0t + (1.0 - principled_w.f0t) * s);
#endif
  return sum;
}

#if (defined(LUCENT_WORLD_MAP) || defined(LUCENT_WORLD_CONSTANT)) && defined(GPU_FRAGMENT_SHADER)
/* The world's light on the glossy lobes and the sheen (world_light.glsl), by the split sum
 * (Karis 2013): each lobe's closure weight and albedo at this view (principled_layers) times
 * the world's radiance over the lobe (world_light.glsl WORLD_GLOSSY: its own directions, or
 * the split sum's prefiltered level); the sheen, a broad lobe, takes the irradiance at its
 * normal. The anisotropic lobes read the isotropic lobe of their mean roughness. */
vec3 principled_world(vec3 V)
{
  vec3 sum = vec3(0.0);
#  ifdef LUCENT_PRINCIPLED_SHEEN
  sum += principled_w.sheen * world_irradiance(principled_w.sheen_N) / LUCENT_PI;
#  endif
#  ifdef LUCENT_PRINCIPLED_COAT
  sum += principled_w.env_coat * WORLD_GLOSSY(principled_coat_N, V, principled_w.coat_alpha);
#  endif
  vec3 albedo = principled_w.env_glossy + principled_w.env_metal + principled_w.env_spec;
  if (max(albedo.r, max(albedo.g, albedo.b)) > 0.0) {
    sum += albedo * WORLD_GLOSSY(principled_specular_N, V, principled_w.alpha);
  }
  return sum;
}
#endif
