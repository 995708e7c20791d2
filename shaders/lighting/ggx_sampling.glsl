/* Sampling the GGX lobe: the glossy quadratures of the world (world_light.glsl) and of area
 * lights (shading.glsl area_light_specular), and Smith's Lambda of GGX (height-correlated
 * masking) the Principled lobes use too. Needs guards.glsl. */

float ggx_lambda(float cos_n, float alpha2)
{
  float c2 = max(cos_n * cos_n, 1e-30);
  return 0.5 * (sqrt(1.0 + alpha2 * max(1.0 / c2 - 1.0, 0.0)) - 1.0);
}

/* Van der Corput's radical inverse of i in base 2 (the Hammersley set's second coordinate). */
float radical_inverse(uint i)
{
  i = (i << 16u) | (i >> 16u);
  i = ((i & 0x55555555u) << 1u) | ((i & 0xAAAAAAAAu) >> 1u);
  i = ((i & 0x33333333u) << 2u) | ((i & 0xCCCCCCCCu) >> 2u);
  i = ((i & 0x0F0F0F0Fu) << 4u) | ((i & 0xF0F0F0F0u) >> 4u);
  i = ((i & 0x00FF00FFu) << 8u) | ((i & 0xFF00FF00u) >> 8u);
  return float(i) * 2.3283064365386963e-10;
}

/* A GGX visible normal about +z for the local view Vl (Heitz 2018, "Sampling the GGX
 * Distribution of Visible Normals"; twin: principled_tables.vndf_samples). */
vec3 ggx_vndf_sample(vec3 Vl, float alpha, vec2 u)
{
  vec3 Vh = normalize(vec3(alpha * Vl.x, alpha * Vl.y, Vl.z));
  float lensq = Vh.x * Vh.x + Vh.y * Vh.y;
  vec3 T1 = (lensq > 1e-7) ? vec3(-Vh.y, Vh.x, 0.0) * inversesqrt(lensq) : vec3(1.0, 0.0, 0.0);
  vec3 T2 = cross(Vh, T1);
  float r = sqrt(u.x);
  float phi = 2.0 * LUCENT_PI * u.y;
  float t1 = r * cos(phi);
  float s = 0.5 * (1.0 + Vh.z);
  float t2 = (1.0 - s) * sqrt(max(1.0 - t1 * t1, 0.0)) + s * r * sin(phi);
  vec3 Nh = t1 * T1 + t2 * T2 + sqrt(max(0.0, 1.0 - t1 * t1 - t2 * t2)) * Vh;
  return normalize(vec3(alpha * Nh.x, alpha * Nh.y, max(0.0, Nh.z)));
}

/* The solid-angle density of ggx_vndf_sample's reflected directions: G1(V) D(H) / (4 N.V)
 * (Heitz 2018, eq. 17 with the reflection's Jacobian 1 / (4 V.H)), for unit N, V, L. The
 * sine of the half angle comes from the cross product, as in ggx_single_scatter. */
float ggx_vndf_pdf(vec3 N, vec3 V, vec3 L, float alpha)
{
  float cos_nv = dot(N, V);
  if (cos_nv <= 0.0) {
    return 0.0;
  }
  float alpha2 = alpha * alpha;
  vec3 NxH = cross(N, safe_normalize(V + L));
  float s2 = min(dot(NxH, NxH), 1.0);
  float d = s2 + alpha2 * (1.0 - s2);
  float D = alpha2 / (LUCENT_PI * d * d);
  return D / ((1.0 + ggx_lambda(cos_nv, alpha2)) * 4.0 * cos_nv);
}
