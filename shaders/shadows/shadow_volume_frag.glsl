/* Shadow volume counting: +count_sign on front faces, -count_sign on back faces, summed by
 * additive blending into an R32F target (the gpu module has no stencil buffer).
 * z-pass: depth test LESS, count_sign = +1; z-fail: depth test GREATER, count_sign = -1.
 * Either way a pixel is in shadow where the sum is > 0. */
void main()
{
  out_count = gl_FrontFacing ? count_sign : -count_sign;
}
