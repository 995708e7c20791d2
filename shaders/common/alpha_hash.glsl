/* Hashed alpha (Blender's Dithered render method), stratified over the AA samples: a fragment
 * of alpha a is kept in sample k of N when a > fract(u + (k + 0.5) / N), u a hash of the pixel
 * and the primitive. Over the N samples a pixel is covered round(a N) +- 1 times (not a
 * binomial count), and averaged over u the coverage is exactly a, which is how Cycles
 * composites a Principled Alpha (a transparent closure of weight 1 - a). The primitive and
 * the object (alpha_seed) in the hash decorrelate overlapping layers: with one threshold per
 * pixel, a layer behind another of the same alpha would be dropped exactly where the front one
 * is, and never seen. Every pass of a sample (surfaces, depth under shadow masks) drops the
 * same fragments: they read the same frame_block.sample_info. */

/* 32 good bits of PCG3D (hash.glsl). */
uint alpha_hash(uvec3 v)
{
  return pcg3d(v).x;
}

#ifdef GPU_FRAGMENT_SHADER /* gl_FragCoord, gl_PrimitiveID */
bool alpha_hashed_keep(float alpha)
{
  uvec2 pixel = uvec2(gl_FragCoord.xy + frame_block.sample_info.zw); /* in the whole frame */
  uvec3 key = uvec3(pixel, uint(gl_PrimitiveID) * 65599u + uint(alpha_seed));
  float u = float(alpha_hash(key) >> 8u) * (1.0 / 16777216.0); /* 24 bits: exact in float */
  float k = frame_block.sample_info.x, n = max(frame_block.sample_info.y, 1.0);
  return alpha > fract(u + (k + 0.5) / n);
}
#endif
