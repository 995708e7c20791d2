/* Depth of field by gathering (twin: reference/dof_gather.py; docs/POST.md): the frame drawn
 * through the lens's centre, then for each pixel p the pattern's points q over the largest
 * circle of confusion that can reach p (its tile neighbourhood's, dof_tiles_frag.glsl), in two
 * layers:
 * - background: points at p's depth or behind it, each weighed 1 / c_q^2 (its light spread
 *   over its circle c_q) where its circle covers p, but no further than p's own circle (a
 *   point behind an in-focus pixel does not bleed over it), p itself included;
 * - foreground: points nearer than p whose circle covers p, their coverage of p,
 *   sum (A / (pi c_q^2)) (A: the area a point stands for), the layer's opacity;
 * and p = mix(background, foreground, opacity). Each point's pixel offset is rounded and its
 * reach measured in units of the aperture's shape (dof_coc.glsl: Blender's thin lens). The
 * pattern texture holds the points on the unit shape (core/post/dof_pass.py). */

void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(frame_color, 0);
  float zp = texelFetch(frame_depth, p, 0).r;
  float cp = max(abs(dof_coc(zp)), LUCENT_DOF_MIN_COC);
  vec4 centre = texelFetch(frame_color, p, 0);
  float wp = 1.0 / (cp * cp);
  vec4 background = centre * wp;
  float background_weight = wp;
  vec4 foreground = vec4(0.0);
  float foreground_weight = 0.0, opacity = 0.0;
  int count = int(dof_shape.w);
  float reach_here = texelFetch(dof_neighbors, p / LUCENT_DOF_TILE, 0).r;
  float area = LUCENT_PI * reach_here * reach_here / float(count);
  for (int k = 0; k < count; k++) {
    ivec2 offset = ivec2(floor(texelFetch(dof_pattern, ivec2(k, 0), 0).xy * reach_here + 0.5));
    ivec2 q = clamp(p + offset, ivec2(0), size - 1);
    float zq = texelFetch(frame_depth, q, 0).r;
    float cq = max(abs(dof_coc(zq)), LUCENT_DOF_MIN_COC);
    float reach = shape_distance(vec2(offset));
    if (zq >= zp) {
      if (reach <= min(cq, cp)) {
        float w = 1.0 / (cq * cq);
        background += texelFetch(frame_color, q, 0) * w;
        background_weight += w;
      }
    }
    else if (reach <= cq) {
      float w = 1.0 / (cq * cq);
      foreground += texelFetch(frame_color, q, 0) * w;
      foreground_weight += w;
      opacity += area * w / LUCENT_PI;
    }
  }
  vec4 back = background / background_weight;
  vec4 front = (foreground_weight > 0.0) ? foreground / foreground_weight : back;
  out_color = mix(back, front, clamp(opacity, 0.0, 1.0));
}
