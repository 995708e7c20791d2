/* Image lookups that reproduce Blender's Image Texture node with Linear interpolation and
 * Repeat extension, as Cycles evaluates it: bilinear over texel centres, no mipmaps, UV wrapped
 * per texel so there is no seam at the tile border. */
vec4 texture_linear_repeat(sampler2D tex, vec2 uv)
{
  ivec2 size = textureSize(tex, 0);
  vec2 st = uv * vec2(size) - 0.5;
  vec2 base = floor(st);
  vec2 f = st - base;
  ivec2 i0 = ivec2(base);
  ivec2 a = ((i0 % size) + size) % size;
  ivec2 b = (((i0 + 1) % size) + size) % size;
  vec4 c00 = texelFetch(tex, ivec2(a.x, a.y), 0);
  vec4 c10 = texelFetch(tex, ivec2(b.x, a.y), 0);
  vec4 c01 = texelFetch(tex, ivec2(a.x, b.y), 0);
  vec4 c11 = texelFetch(tex, ivec2(b.x, b.y), 0);
  return mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
}
