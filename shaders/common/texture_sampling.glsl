/* Image lookups that reproduce Blender's Image Texture node with Linear interpolation and
 * Repeat extension, as Cycles evaluates it: bilinear over texel centres, no mipmaps, UV wrapped
 * per texel so there is no seam at the tile border. Float64 twin:
 * addon/reference/texture_sampling.py. */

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

/* IEC 61966-2-1 (what Blender's "sRGB" colour space decodes), on the RGB of 8-bit texels.
 * Decoded here, not by an sRGB texture format: llvmpipe's hardware decode is up to 2.5 % off
 * (measured on all 256 codes, mean 0.5 %), and this is exact and has a twin. */
vec4 srgb_to_linear(vec4 c)
{
  vec3 low = c.rgb / 12.92;
  vec3 high = pow((c.rgb + 0.055) / 1.055, vec3(2.4));
  return vec4(mix(high, low, vec3(lessThanEqual(c.rgb, vec3(0.04045)))), c.a);
}

vec4 texture_linear_repeat(sampler2D tex, vec2 uv)
{
  ivec2 size = textureSize(tex, 0);
  vec2 st = uv * vec2(size) - 0.5;
  vec2 base = floor(st);
  vec2 f = st - base;
  ivec2 a = texel_wrap(base, size);
  ivec2 b = a + 1;
  b -= size * ivec2(greaterThanEqual(b, size));
  vec4 c00 = texelFetch(tex, ivec2(a.x, a.y), 0);
  vec4 c10 = texelFetch(tex, ivec2(b.x, a.y), 0);
  vec4 c01 = texelFetch(tex, ivec2(a.x, b.y), 0);
  vec4 c11 = texelFetch(tex, ivec2(b.x, b.y), 0);
  return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}

/* A premultiplied texel's colour divided by its alpha again (Cycles' svm_image_texture with
 * NODE_IMAGE_ALPHA_UNASSOCIATE; an alpha of 0 or 1 is left as it is). */
vec4 unassociate_alpha(vec4 c)
{
  return (c.a != 0.0 && c.a != 1.0) ? vec4(c.rgb / c.a, c.a) : c;
}

/* An 8-bit sRGB image as Cycles samples it (svm_image_texture with the image stored as sRGB
 * bytes, NODE_IMAGE_COMPRESS_AS_SRGB): the bytes are filtered, then the result decoded. */
vec4 texture_srgb_linear_repeat(sampler2D tex, vec2 uv)
{
  return srgb_to_linear(texture_linear_repeat(tex, uv));
}
