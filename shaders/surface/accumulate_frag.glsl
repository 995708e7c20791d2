/* Adds a batch of weighted AA samples into the accumulation target (additive blending): one
 * full-screen pass per batch instead of one per sample, since a pass costs about as much as
 * its read-modify-write of the target (2.6 ms at 960x540 on llvmpipe). sum_samples is
 * generated for the batch's sample count (addon/core/variant.py accumulate_glsl). */
void main()
{
  out_color = sum_samples(ivec2(gl_FragCoord.xy)) * sample_weight;
}
