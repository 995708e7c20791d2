/* Cycles' Principled BSDF (v2, Blender 4.2+) for light from one direction, as Cycles
 * evaluates it (intern/cycles/kernel/closure/bsdf_microfacet.h, bsdf_util.h, svm/closure.h).
 * Float64 twin: addon/reference/principled.py (same names). V towards the viewer, L towards
 * the light; lobes return f * cos(N, L). Needs guards.glsl and lights.glsl (orthonormal_frame). */

/* Cycles' BSDF_ROUGHNESS_SQ_THRESH: a lobe with alpha^2 at or below it is a mirror, which a
 * light from one direction never hits (addon/reference/principled.py SINGULAR_ALPHA_SQ). */
#define LUCENT_SINGULAR_ALPHA_SQ 2e-10

float fresnel_dielectric(float cos_i, float eta)
{
  cos_i = abs(cos_i);
  float eta_cos_t_sq = eta * eta - (1.0 - cos_i * cos_i);
  if (eta_cos_t_sq <= 0.0) {
    return 1.0; /* total internal reflection */
  }
  float cos_t = -sqrt(eta_cos_t_sq) / eta;
  float r_s = (cos_i + eta * cos_t) / (cos_i - eta * cos_t);
  float r_p = (cos_t + eta * cos_i) / (eta * cos_i - cos_t);
  return 0.5 * (r_s * r_s + r_p * r_p);
}

/* The hemispherical average of fresnel_dielectric (the Kulla-Conty fit Cycles uses). */
float fresnel_dielectric_fss(float eta)
{
  return (eta < 1.0) ? 0.997118 + eta * (0.1014 - eta * (0.965241 + eta * 0.130607)) :
                       (eta - 1.0) / (4.08567 + 1.00071 * eta);
}

float f0_from_ior(float ior)
{
  float r = (ior - 1.0) / (ior + 1.0);
  return r * r;
}

/* Cycles clamps F0 to this when it turns Specular IOR Level into an IOR (twin: MAX_F0). */
#define LUCENT_MAX_F0 0.99

/* The dielectric lobe's eta, F0(eta), tinted F0 and Fss (twin: dielectric), for a graph that
 * sets the IOR, Specular IOR Level or Specular Tint per pixel. */
void principled_dielectric(float ior, float level, vec3 tint, out float eta, out float f0_eta,
                           out vec3 f0t, out vec3 fss)
{
  ior = max(ior, 1e-5);
  level = max(level, 0.0);
  eta = ior;
  float f0 = f0_from_ior(ior);
  if (level != 0.5) {
    f0 *= 2.0 * level;
    float c = sqrt(clamp(f0, 0.0, LUCENT_MAX_F0));
    eta = (1.0 + c) / (1.0 - c);
    eta = (ior < 1.0) ? 1.0 / eta : eta;
  }
  f0_eta = f0_from_ior(eta);
  f0t = clamp(f0 * max(tint, vec3(0.0)), 0.0, 1.0);
  float s = clamp((fresnel_dielectric_fss(eta) - f0_eta) / (1.0 - f0_eta), 0.0, 1.0);
  fss = f0t + (1.0 - f0t) * s;
}

vec3 fresnel_f82(float cos_i, vec3 f0, vec3 b)
{
  float s = clamp(1.0 - cos_i, 0.0, 1.0);
  float s5 = s * s * s * s * s;
  return clamp(f0 + (1.0 - f0) * s5 - b * cos_i * s5 * s, 0.0, 1.0);
}

/* D * G2 / (4 cos(N,V)) with F = 1 (height-correlated Smith), i.e. the lobe times cos(N,L);
 * writes H.V for the Fresnel term. */
float ggx_single_scatter(vec3 N, vec3 L, vec3 V, float alpha, out float cos_hv)
{
  float alpha2 = alpha * alpha;
  float cos_nv = dot(N, V), cos_nl = dot(N, L);
  vec3 H = safe_normalize(V + L);
  cos_hv = dot(H, V);
  if (cos_nv <= 0.0 || cos_nl < 0.0 || alpha2 <= LUCENT_SINGULAR_ALPHA_SQ) {
    return 0.0;
  }
  /* sin^2 of the half angle from the cross product: 1 - (N.H)^2 cancels in float32 near the
   * peak of a sharp lobe (2.4e-4 of the peak at alpha 0.02), |N x H|^2 does not. */
  vec3 NxH = cross(N, H);
  float s2 = min(dot(NxH, NxH), 1.0);
  float d = s2 + alpha2 * (1.0 - s2);
  float D = alpha2 / (LUCENT_PI * d * d);
  return D / cos_nv * 0.25 / (1.0 + ggx_lambda(cos_nv, alpha2) + ggx_lambda(cos_nl, alpha2));
}

/* Cycles' Principled anisotropy: aspect = sqrt(1 - 0.9 anisotropic), alpha_x = alpha / aspect,
 * alpha_y = alpha * aspect (twin: ANISOTROPIC_ASPECT_SCALE, anisotropic_alphas). */
#define LUCENT_ANISOTROPIC_ASPECT_SCALE 0.9
/* Length of N x T below which the anisotropic tangent is degenerate (on the object's Z axis,
 * or along N): any frame about N instead of a normalised zero vector (twin: TANGENT_MIN_LEN). */
#define LUCENT_TANGENT_MIN_LEN 1e-10

vec2 anisotropic_alphas(float alpha, float anisotropic)
{
  float aspect = sqrt(1.0 - clamp(anisotropic, 0.0, 1.0) * LUCENT_ANISOTROPIC_ASPECT_SCALE);
  return vec2(alpha / aspect, alpha * aspect);
}

vec3 rotate_around_axis(vec3 p, vec3 axis, float angle)
{
  float c = cos(angle), s = sin(angle);
  return p * c + cross(axis, p) * s + axis * dot(axis, p) * (1.0 - c);
}

/* The anisotropic frame (X, Y): Cycles' default Tangent (primitive_tangent: `radial`, the
 * direction about the object's Z axis from the Generated coordinate through the normal
 * matrix, made perpendicular to the smooth normal), turned about N by 2 pi rotation, then
 * make_orthonormals_tangent(N, T). */
void principled_tangent(vec3 smooth_N, vec3 N, vec3 radial, float rotation, out vec3 X, out vec3 Y)
{
  vec3 T = cross(smooth_N, safe_normalize(cross(radial, smooth_N)));
  T = rotate_around_axis(T, N, 2.0 * LUCENT_PI * rotation);
  Y = cross(N, T);
  float len = length(Y);
  if (len > LUCENT_TANGENT_MIN_LEN) {
    Y /= len;
  }
  else {
    vec3 unused;
    orthonormal_frame(N, Y, unused); /* lights.glsl */
  }
  X = cross(Y, N);
}

/* ggx_single_scatter for Cycles' anisotropic GGX (bsdf_aniso_D, bsdf_aniso_lambda) in the
 * frame (X, Y, N). */
float ggx_aniso_lambda(vec3 w, vec3 X, vec3 Y, float cos_n, vec2 alpha)
{
  float c2 = max(cos_n * cos_n, 1e-30);
  float ax = alpha.x * dot(X, w), ay = alpha.y * dot(Y, w);
  return 0.5 * (sqrt(1.0 + (ax * ax + ay * ay) / c2) - 1.0);
}

float ggx_single_scatter_aniso(vec3 N, vec3 X, vec3 Y, vec3 L, vec3 V, vec2 alpha, out float cos_hv)
{
  vec3 H = safe_normalize(V + L);
  cos_hv = dot(H, V);
  float cos_nv = dot(N, V), cos_nl = dot(N, L);
  if (cos_nv <= 0.0 || cos_nl < 0.0 || alpha.x * alpha.y <= LUCENT_SINGULAR_ALPHA_SQ) {
    return 0.0;
  }
  vec3 h = vec3(dot(X, H) / alpha.x, dot(Y, H) / alpha.y, dot(N, H));
  float h2 = dot(h, h);
  float D = 1.0 / (LUCENT_PI * alpha.x * alpha.y * h2 * h2);
  return D / cos_nv * 0.25 /
         (1.0 + ggx_aniso_lambda(V, X, Y, cos_nv, alpha) + ggx_aniso_lambda(L, X, Y, cos_nl, alpha));
}

/* Cycles' Principled diffuse with Diffuse Roughness (bsdf_oren_nayar.h): Fujii's improved
 * Oren-Nayar and OpenPBR's multiple-scattering term (twin: oren_nayar_*). */
float oren_nayar_g(float cos_theta)
{
  if (cos_theta < 1e-6) {
    return (0.5 * LUCENT_PI - 2.0 / 3.0) - cos_theta; /* tan(theta) misbehaves: Taylor */
  }
  float s = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
  float theta = acos(clamp(cos_theta, -1.0, 1.0));
  return s * (theta - 2.0 / 3.0 - s * cos_theta) + 2.0 / 3.0 * (s / cos_theta) * (1.0 - s * s * s);
}

vec2 oren_nayar_ab(float sigma)
{
  sigma = clamp(sigma, 0.0, 1.0);
  float a = 1.0 / (LUCENT_PI + sigma * (0.5 * LUCENT_PI - 2.0 / 3.0));
  return vec2(a, sigma * a);
}

/* E_ms (1 - E_v) without its sigma / (pi + c0 sigma) factor: 1 - E = sigma (c0 - G) /
 * (pi + c0 sigma), so sigma cancels where Cycles' E_avg / (1 - E_avg) divides by a float32
 * zero as sigma -> 0 (twin: oren_nayar_multiscatter, which explains the algebra). */
/* Cycles' FLT_MIN under t / max(N.L, N.V): t > 0 with both cosines 0 (light and view on the
 * horizon) would divide by zero; 1e-38 would be a denormal, which the GPU may flush to 0. */
#define LUCENT_FLT_MIN 1.17549435e-38
#define LUCENT_ON_C0 (0.5 * LUCENT_PI - 2.0 / 3.0)
#define LUCENT_ON_C1 ((2.0 * LUCENT_PI - 5.6) / 3.0)
vec3 oren_nayar_multiscatter(vec3 albedo, float sigma, float cos_nv)
{
  albedo = clamp(albedo, 0.0, 1.0);
  sigma = clamp(sigma, 0.0, 1.0);
  float one_minus_avg = (LUCENT_ON_C0 - LUCENT_ON_C1) * sigma / (LUCENT_PI + LUCENT_ON_C0 * sigma);
  float ratio = (LUCENT_PI + LUCENT_ON_C1 * sigma) /
                ((LUCENT_ON_C0 - LUCENT_ON_C1) * (LUCENT_PI + LUCENT_ON_C0 * sigma));
  float loss_v = LUCENT_ON_C0 - oren_nayar_g(max(cos_nv, 0.0));
  vec3 e_ms = albedo * albedo / (LUCENT_PI * (1.0 - albedo * one_minus_avg));
  return e_ms * (ratio * loss_v);
}

/* f * cos per unit albedo. */
vec3 oren_nayar_cos(vec3 N, vec3 L, vec3 V, float sigma, vec3 multiscatter)
{
  vec2 ab = oren_nayar_ab(sigma);
  float nl = max(dot(N, L), 0.0);
  float nv = max(dot(N, V), 0.0);
  float t = dot(L, V) - nl * nv;
  if (t > 0.0) {
    t /= max(nl, nv) + LUCENT_FLT_MIN;
  }
  float loss_l = ab.y * (LUCENT_ON_C0 - oren_nayar_g(nl));
  return nl * (vec3(ab.x + ab.y * t) + multiscatter * loss_l);
}

/* Cycles' ensure_valid_specular_reflection (kernel/closure/bsdf_util.h): where the mirror
 * direction of I about the shading normal N would go below the geometric surface Ng, N is
 * raised towards Ng just enough that it leaves at `threshold` above it (a quartic in N.z
 * with one valid root). Used by the glossy lobes with Bump Map Correction (twin: same name). */
vec3 ensure_valid_specular_reflection(vec3 Ng, vec3 I, vec3 N)
{
  vec3 R = 2.0 * dot(N, I) * N - I;
  float Iz = dot(I, Ng);
  float threshold = min(0.9 * Iz, 0.01);
  if (dot(Ng, R) >= threshold) {
    return N;
  }
  vec3 X = N - dot(N, Ng) * Ng;
  float len_sq = dot(X, X);
  X = (len_sq > LUCENT_MIN_LEN_SQ) ? X * inversesqrt(len_sq) : N;
  float Ix = dot(I, X);
  float a = Ix * Ix + Iz * Iz;
  float b = 2.0 * (a + Iz * threshold);
  float c = (threshold + Iz) * (threshold + Iz);
  float root = sqrt(max(b * b - 4.0 * a * c, 0.0));
  /* Cycles' (b - root) / 4a for Ix >= 0, written c / (b + root) (the same in exact
   * arithmetic): b - root cancels in float32 where 4ac is small. */
  float Nz2 = (Ix < 0.0) ? 0.25 * (b + root) / a : c / (b + root);
  return sqrt(max(1.0 - Nz2, 0.0)) * X + sqrt(max(Nz2, 0.0)) * Ng;
}

/* The normal the glossy lobes (coat, metal, specular, a Glossy BSDF) see: the shading normal,
 * or with Bump Map Correction the one ensure_valid_specular_reflection gives. Set by the
 * fragment stage before the layers (shared by a mixed shader's two closure stacks). */
vec3 principled_specular_N;
/* The coat's normal: Cycles' Coat Normal unlinked is the shading normal before normal and
 * bump mapping (sd->N), not the BSDF's Normal; with Bump Map Correction as the lobes' above. */
vec3 principled_coat_N;

/* Cycles' energy compensation (microfacet_ggx_preserve_energy): x the lobe multiplier, the
 * closure weight multiplier (what layering subtracts) is x * e. */
vec3 multiscatter_lobe(vec3 fss, float e, float e_avg)
{
  e = max(e, 1e-7);
  vec3 fms = fss * e_avg / (1.0 - fss * (1.0 - e_avg));
  return 1.0 + fms * (1.0 - e) / e;
}

/* A table row read at mu (node k at k / (n - 1)), as Cycles' lookup_table_read. */
float lut_mix(float v0, float v1, float t)
{
  return v0 * (1.0 - t) + v1 * t;
}

/* Cycles' tables read at a per-pixel roughness (addon/reference/principled_tables.py
 * ggx_e_at / s_ior_at): `ggx_e` is 32 x 32 (x roughness, y view cosine), `s_ior` the 16^3
 * table as 16 layers of 16 x 16 side by side (x = layer * 16 + roughness node); both in the
 * red channel, node-centred. */
float table_bilinear(sampler2D table, int x0, int nx, int ny, float x, float y)
{
  float fx = clamp(x, 0.0, 1.0) * float(nx - 1);
  float fy = clamp(y, 0.0, 1.0) * float(ny - 1);
  int ix = min(int(fx), nx - 1), iy = min(int(fy), ny - 1);
  int jx = min(ix + 1, nx - 1), jy = min(iy + 1, ny - 1);
  float tx = fx - float(ix), ty = fy - float(iy);
  float row0 = lut_mix(texelFetch(table, ivec2(x0 + ix, iy), 0).r,
                       texelFetch(table, ivec2(x0 + jx, iy), 0).r, tx);
  float row1 = lut_mix(texelFetch(table, ivec2(x0 + ix, jy), 0).r,
                       texelFetch(table, ivec2(x0 + jx, jy), 0).r, tx);
  return lut_mix(row0, row1, ty);
}

float ggx_e_at(sampler2D ggx_e, float rough, float mu)
{
  return table_bilinear(ggx_e, 0, 32, 32, rough, mu);
}

/* z = F0^(1/4) of the dielectric: the two layers around it, then between them. */
float s_ior_at(sampler2D s_ior, float rough, float mu, float z)
{
  float fz = clamp(z, 0.0, 1.0) * 15.0;
  int iz = min(int(fz), 15), jz = min(iz + 1, 15);
  return lut_mix(table_bilinear(s_ior, iz * 16, 16, 16, rough, mu),
                 table_bilinear(s_ior, jz * 16, 16, 16, rough, mu),
                 fz - float(iz));
}
