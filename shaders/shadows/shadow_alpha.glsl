/* Transparent shadows from a caster's alpha (Cycles lets 1 - alpha of the light through a
 * Principled Alpha). The shadow map holds one depth a texel, so a caster of alpha a is written
 * in a fraction a of its texels, by an 8 x 8 ordered dither (Bayer): any 4 x 4 block of texels
 * holds the fraction to 1/16, so the shadow filter (PCF, Poisson, PCSS) reads about 1 - a.
 * The pattern is shifted per primitive and object so that layers behind each other do not drop
 * the same texels (which would let through 1 - max(a) instead of the product of 1 - a). */

/* Bayer's matrix of order 8: the bits of (x ^ y, x) interleaved and reversed. In (0, 1). */
float bayer8(uvec2 p)
{
  uint x = p.x & 7u, y = p.y & 7u;
  uint v = x ^ y;
  uint index = ((v & 1u) << 5u) | ((x & 1u) << 4u) | ((v & 2u) << 2u) | ((x & 2u) << 1u) |
               ((v & 4u) >> 1u) | ((x & 4u) >> 2u);
  return (float(index) + 0.5) / 64.0;
}

#ifdef GPU_FRAGMENT_SHADER
bool shadow_alpha_keep(float alpha)
{
  uint shift = uint(gl_PrimitiveID) * 2654435761u + uint(alpha_seed) * 40503u;
  shift ^= shift >> 15u;
  uvec2 p = uvec2(gl_FragCoord.xy) + uvec2(shift & 7u, (shift >> 3u) & 7u);
  return alpha > bayer8(p);
}
#endif
