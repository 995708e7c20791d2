/* Image lookups that reproduce Blender's Image Texture node as Cycles evaluates it
 * (kernel/device/cpu/image.h): Linear (bilinear over texel centres), Closest and Cubic (the
 * cubic B-spline) interpolation; Repeat, Extend, Clip and Mirror extension, per texel so there
 * is no seam at the tile border; and trilinear mipmaps. Float64 twin:
 * addon/reference/texture_sampling.py. */

/* Extension modes: the index in addon/core/material_ir.py EXTENSIONS (a literal per call). */
#define EXTENSION_REPEAT 0
#define EXTENSION_EXTEND 1
#define EXTENSION_CLIP 2
#define EXTENSION_MIRROR 3

/* Texel index i wrapped into [0, size). Not `((i % size) + size) % size`: GLSL leaves `%`
 * undefined for negative operands, and Mesa's llvmpipe computes it as unsigned (-1 % 37 = 6),
 * which fetched a wrong texel for every uv < 0.5 texel. The float floor is exact for
 * |i| < 2^24; the two corrections catch a rounded quotient beyond that. */
ivec2 texel_wrap(vec2 i, ivec2 size)
{
  vec2 fsize = vec2(size);
  ivec2 w = ivec2(i - fsize * floor(i / fsize));
  w += size * ivec2(lessThan(w, ivec2(0)));
  w -= size * ivec2(greaterThanEqual(w, size));
  return w;
}

/* Texel i (integer-valued: float indices stay exact to 2^24 and never overflow an int) of a
 * size-texel rectangle at `origin` under an extension mode: Repeat wraps, Extend clamps,
 * Mirror reflects (Cycles' wrap_mirror), Clip reads transparent black outside. */
vec4 texel_fetch_extended(sampler2D tex, ivec2 origin, vec2 i, ivec2 size, int extension)
{
  vec2 fsize = vec2(size);
  ivec2 j;
  if (extension == EXTENSION_REPEAT) {
    j = texel_wrap(i, size);
  }
  else if (extension == EXTENSION_MIRROR) {
    vec2 m = mod(abs(i + vec2(lessThan(i, vec2(0.0)))), 2.0 * fsize); /* m >= 0 */
    j = ivec2(mix(m, 2.0 * fsize - m - 1.0, vec2(greaterThanEqual(m, fsize))));
  }
  else {
    if (extension == EXTENSION_CLIP &&
        (any(lessThan(i, vec2(0.0))) || any(greaterThanEqual(i, fsize)))) {
      return vec4(0.0);
    }
    j = ivec2(clamp(i, vec2(0.0), fsize - 1.0));
  }
  return texelFetch(tex, origin + j, 0);
}

/* IEC 61966-2-1 (what Blender's "sRGB" colour space decodes), on the RGB of 8-bit texels.
 * Decoded here, not by an sRGB texture format: llvmpipe's hardware decode is up to 2.5 % off
 * (measured on all 256 codes, mean 0.5 %), and this is exact and has a twin. */
vec4 srgb_to_linear(vec4 c)
{
  vec3 low = c.rgb / 12.92;
  vec3 high = pow((c.rgb + 0.055) / 1.055, vec3(2.4));
  return vec4(mix(high, low, vec3(lessThanEqual(c.rgb, vec3(0.04045)))), c.a);
}

/* Bilinear over the texel centres of the size-texel rectangle at `origin` of `tex` (one
 * image, or one level of a mip atlas), under an extension mode (Cycles' interp_linear). */
vec4 texture_rect_linear(sampler2D tex, vec2 uv, ivec2 origin, ivec2 size, int extension)
{
  vec2 st = uv * vec2(size) - 0.5;
  vec2 base = floor(st);
  vec2 f = st - base;
  vec4 c00 = texel_fetch_extended(tex, origin, base, size, extension);
  vec4 c10 = texel_fetch_extended(tex, origin, base + vec2(1.0, 0.0), size, extension);
  vec4 c01 = texel_fetch_extended(tex, origin, base + vec2(0.0, 1.0), size, extension);
  vec4 c11 = texel_fetch_extended(tex, origin, base + vec2(1.0, 1.0), size, extension);
  return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}

/* Closest: the texel the point falls in (Cycles' interp_closest). */
vec4 texture_rect_closest(sampler2D tex, vec2 uv, ivec2 origin, ivec2 size, int extension)
{
  return texel_fetch_extended(tex, origin, floor(uv * vec2(size)), size, extension);
}

/* Cycles' cubic B-spline weights of the four texels around t in [0, 1). */
vec4 cubic_bspline_weights(float t)
{
  return vec4((((-1.0 / 6.0) * t + 0.5) * t - 0.5) * t + (1.0 / 6.0),
              ((0.5 * t - 1.0) * t) * t + (2.0 / 3.0),
              ((-0.5 * t + 0.5) * t + 0.5) * t + (1.0 / 6.0),
              (1.0 / 6.0) * t * t * t);
}

/* Cubic: the B-spline over 4 x 4 texels (Cycles' interp_cubic; Smart is the same there). */
vec4 texture_rect_cubic(sampler2D tex, vec2 uv, ivec2 origin, ivec2 size, int extension)
{
  vec2 st = uv * vec2(size) - 0.5;
  vec2 base = floor(st);
  vec2 f = st - base;
  vec4 u = cubic_bspline_weights(f.x);
  vec4 v = cubic_bspline_weights(f.y);
  vec4 sum = vec4(0.0);
  for (int j = 0; j < 4; j++) {
    vec4 row = vec4(0.0);
    for (int i = 0; i < 4; i++) {
      vec2 at = base + vec2(float(i - 1), float(j - 1));
      row += u[i] * texel_fetch_extended(tex, origin, at, size, extension);
    }
    sum += v[j] * row;
  }
  return sum;
}

vec4 texture_linear_repeat(sampler2D tex, vec2 uv)
{
  return texture_rect_linear(tex, uv, ivec2(0), textureSize(tex, 0), EXTENSION_REPEAT);
}

/* A premultiplied texel's colour divided by its alpha again (Cycles' svm_image_texture with
 * NODE_IMAGE_ALPHA_UNASSOCIATE; an alpha of 0 or 1 is left as it is). */
vec4 unassociate_alpha(vec4 c)
{
  return (c.a != 0.0 && c.a != 1.0) ? vec4(c.rgb / c.a, c.a) : c;
}

/* Mipmapped images: one atlas per image, laid out by addon/core/mip_chain.py (level 0 at the
 * origin, level k >= 1 at (W, sum_{j<k} H >> j), W >> k by H >> k, down to where the smaller
 * side is 1; the atlas W + max(1, W >> 1) wide, H high), read trilinearly: two bilinear
 * levels mixed by the fraction of the level of detail. */
ivec2 mip_base_size(sampler2D atlas)
{
  ivec2 a = textureSize(atlas, 0);
  return ivec2((2 * a.x + 1) / 3, a.y); /* the W whose W + max(1, W >> 1) is a.x */
}

int mip_level_count(ivec2 size0)
{
  return findMSB(max(min(size0.x, size0.y), 1)) + 1;
}

/* Level k's rectangle of the atlas: (origin, size). */
ivec4 mip_level_rect(ivec2 size0, int k)
{
  ivec2 origin = ivec2(0);
  ivec2 size = size0;
  if (k > 0) {
    origin.x = size0.x;
    for (int j = 1; j < k; j++) {
      origin.y += size0.y >> j;
    }
    size = size0 >> k;
  }
  return ivec4(origin, size);
}

/* Level k's bilinear lookup (within its rectangle of the atlas). */
vec4 texture_level_linear(sampler2D atlas, vec2 uv, ivec2 size0, int k, int extension)
{
  ivec4 rect = mip_level_rect(size0, k);
  return texture_rect_linear(atlas, uv, rect.xy, rect.zw, extension);
}

/* Trilinear at a given level of detail (lod <= 0: level 0 alone, as without mipmaps). */
vec4 texture_lod_linear(sampler2D atlas, vec2 uv, float lod, int extension)
{
  ivec2 size0 = mip_base_size(atlas);
  float top = float(mip_level_count(size0) - 1);
  float l = clamp(lod, 0.0, top);
  int k = int(floor(l));
  float t = l - float(k);
  vec4 c = texture_level_linear(atlas, uv, size0, k, extension);
  return (t > 0.0) ? mix(c, texture_level_linear(atlas, uv, size0, k + 1, extension), t) : c;
}

vec4 texture_lod_linear_repeat(sampler2D atlas, vec2 uv, float lod)
{
  return texture_lod_linear(atlas, uv, lod, EXTENSION_REPEAT);
}

/* Closest and Cubic read level 0 of the atlas (Cycles has no mipmaps; an artist picks
 * Closest for crisp texels). */
vec4 texture_atlas_closest(sampler2D atlas, vec2 uv, int extension)
{
  return texture_rect_closest(atlas, uv, ivec2(0), mip_base_size(atlas), extension);
}

vec4 texture_atlas_cubic(sampler2D atlas, vec2 uv, int extension)
{
  return texture_rect_cubic(atlas, uv, ivec2(0), mip_base_size(atlas), extension);
}

/* The level of detail of uv at this pixel: log2 of the longer pixel footprint in level-0
 * texels (the OpenGL rho), MIP_MIN_FOOTPRINT2 keeping log2 finite where uv is constant, plus
 * `lod_bias` (the shader's MIP_LOD_BIAS: the AA samples of a pixel average the texels too, so
 * each sample's footprint is a pixel's divided by sqrt(samples), see surface_shader.py). */
#ifdef GPU_FRAGMENT_SHADER
#  define MIP_MIN_FOOTPRINT2 1e-20
/* Trilinear with explicit gradients: uv's change across the pixel, duv_dx and duv_dy. */
vec4 texture_grad_linear(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, float lod_bias, int extension)
{
  vec2 size0 = vec2(mip_base_size(atlas));
  vec2 dx = duv_dx * size0;
  vec2 dy = duv_dy * size0;
  float rho2 = max(dot(dx, dx), dot(dy, dy));
  return texture_lod_linear(
      atlas, uv, 0.5 * log2(max(rho2, MIP_MIN_FOOTPRINT2)) + lod_bias, extension);
}

/* (origin, size) in the atlas of the level nearest to the level of detail of gradients
 * duv_dx, duv_dy (texture_rect_linear reads it): a parallax-mapped height's lookups take it
 * once a pixel (material_codegen.py height_function). */
ivec4 texture_level_rect(sampler2D atlas, vec2 duv_dx, vec2 duv_dy, float lod_bias)
{
  ivec2 size0 = mip_base_size(atlas);
  vec2 dx = duv_dx * vec2(size0);
  vec2 dy = duv_dy * vec2(size0);
  float rho2 = max(dot(dx, dx), dot(dy, dy));
  float top = float(mip_level_count(size0) - 1);
  int k = int(floor(clamp(0.5 * log2(max(rho2, MIP_MIN_FOOTPRINT2)) + lod_bias, 0.0, top) + 0.5));
  return mip_level_rect(size0, k);
}

vec4 texture_mip_linear(sampler2D atlas, vec2 uv, float lod_bias, int extension)
{
  return texture_grad_linear(atlas, uv, dFdx(uv), dFdy(uv), lod_bias, extension);
}

/* A lookup at uv = J v_uv + c (the mesh's uv through an affine Mapping, J a mat2). Under
 * parallax mapping (surface/parallax.glsl) its gradients are J times the mesh's uv per pixel:
 * the displaced uv jumps where the view ray passes from one ridge to the next, and its own
 * derivatives there would read a blurred level along each such edge. Otherwise uv's own. */
#  ifdef LUCENT_PARALLAX
#    define texture_uv_mip_linear(atlas, uv, J, lod_bias, extension) \
      texture_grad_linear( \
          atlas, uv, (J) * parallax_duv_dx, (J) * parallax_duv_dy, lod_bias, extension)
#  else
#    define texture_uv_mip_linear(atlas, uv, J, lod_bias, extension) \
      texture_mip_linear(atlas, uv, lod_bias, extension)
#  endif
#endif

/* Cycles' equirectangular mapping (equirectangular_to_direction and its inverse): u = 0.5 -
 * atan2(y, x) / 2 pi, v = 1 - acos(z) / pi, straight up at v = 1 (twins:
 * reference/world_light.py). atan2f(0, 0) is 0 in Cycles; GLSL leaves atan(0, 0) undefined. */
vec3 equirect_direction(vec2 uv)
{
  float phi = LUCENT_PI * (1.0 - 2.0 * uv.x);
  float theta = LUCENT_PI * (1.0 - uv.y);
  return vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
}

vec2 equirect_uv(vec3 d) /* d of unit length */
{
  float u = (d.x == 0.0 && d.y == 0.0) ? 0.5 : 0.5 - atan(d.y, d.x) / (2.0 * LUCENT_PI);
  return vec2(u, 1.0 - acos(clamp(d.z, -1.0, 1.0)) / LUCENT_PI);
}
