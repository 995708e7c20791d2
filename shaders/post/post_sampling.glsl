/* Texel lookups of the post-processing passes, clamped to the image's edge by index, so the
 * float64 twins (addon/reference/bloom.py) read exactly the texels the GPU reads whatever the
 * sampler state Blender binds. */

/* Brightness (max of r, g, b) below which a pixel is black to the bloom's divisions (the
 * soft threshold's share, the clamp's scale): far below any visible light, far above float32's
 * smallest normal, so b / max(b, this) is 1 for every lit pixel and 0 / this is 0. */
#define LUCENT_BLOOM_MIN_BRIGHTNESS 1e-20

/* Rec. 709 luminance weights (Blender's default scene-linear space): the exposure meter's and
 * the greyscale grade's luminance. */
#define LUCENT_LUMA_R 0.2126
#define LUCENT_LUMA_G 0.7152
#define LUCENT_LUMA_B 0.0722
#define LUCENT_LUMINANCE vec3(LUCENT_LUMA_R, LUCENT_LUMA_G, LUCENT_LUMA_B)

vec4 fetch_clamped(sampler2D image, ivec2 texel)
{
  return texelFetch(image, clamp(texel, ivec2(0), textureSize(image, 0) - 1), 0);
}

/* The mean of the 2 x 2 texels around a corner (corner c lies between texels c - 1 and c). */
vec4 box_at_corner(sampler2D image, ivec2 corner)
{
  return 0.25 * (fetch_clamped(image, corner - ivec2(1, 1)) + fetch_clamped(image, corner - ivec2(0, 1)) +
                 fetch_clamped(image, corner - ivec2(1, 0)) + fetch_clamped(image, corner));
}

/* Bilinear lookup at a position in texels (pixel-edge coordinates), clamp to edge. */
vec4 bilinear_clamped(sampler2D image, vec2 position)
{
  vec2 q = position - 0.5;
  vec2 base = floor(q);
  vec2 f = q - base;
  ivec2 t = ivec2(base);
  vec4 a = fetch_clamped(image, t);
  vec4 b = fetch_clamped(image, t + ivec2(1, 0));
  vec4 c = fetch_clamped(image, t + ivec2(0, 1));
  vec4 d = fetch_clamped(image, t + ivec2(1, 1));
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

/* The 3 x 3 tent (1 2 1 / 4 each way) of bilinear lookups one coarse texel apart, around a
 * fine texel's centre `factor` times finer than `coarse`. */
vec4 upsample_tent(sampler2D coarse, vec2 fine_centre, float factor)
{
  vec2 p = fine_centre / factor;
  vec4 sum = vec4(0.0);
  for (int i = -1; i <= 1; i++) {
    for (int j = -1; j <= 1; j++) {
      float weight = (i == 0 ? 0.5 : 0.25) * (j == 0 ? 0.5 : 0.25);
      sum += weight * bilinear_clamped(coarse, p + vec2(float(j), float(i)));
    }
  }
  return sum;
}

float max_rgb(vec3 c)
{
  return max(c.r, max(c.g, c.b));
}
