/* A colour grade from a LUT image (twin: reference/exposure.py grade_lut): the common strip of
 * N slices of N x N texels side by side (N^2 x N; blue picks the slice, red and green the
 * texel in it), applied to the sRGB-encoded colour clamped to [0, 1] (what LUT images are made
 * for), trilinear, decoded back to linear. Needs post_sampling.glsl, texture_sampling.glsl. */

vec3 linear_to_srgb(vec3 c)
{
  c = clamp(c, 0.0, 1.0);
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, c * 12.92, vec3(lessThanEqual(c, vec3(0.0031308))));
}

vec3 grade_lut(sampler2D lut, vec3 color)
{
  float n = float(textureSize(lut, 0).y);
  vec3 c = linear_to_srgb(color) * (n - 1.0);
  float slice = min(floor(c.b), n - 2.0);
  float f = c.b - slice;
  vec2 texel = c.rg + 0.5;
  vec3 a = bilinear_clamped(lut, texel + vec2(slice * n, 0.0)).rgb;
  vec3 b = bilinear_clamped(lut, texel + vec2((slice + 1.0) * n, 0.0)).rgb;
  return srgb_to_linear(vec4(mix(a, b, f), 1.0)).rgb;
}
