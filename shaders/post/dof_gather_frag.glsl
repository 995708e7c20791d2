/* Depth of field by gathering (twin: reference/dof_gather.py; docs/POST.md): the frame drawn
 * through the lens's centre, then for each pixel p the pattern's points q (uniform over the
 * aperture's shape, max_radius px across) in two layers:
 * - background: points at p's depth or behind it, each weighed 1 / c_q^2 (its light spread
 *   over its circle of confusion c_q) where its circle covers p, but no further than p's own
 *   circle (a point behind an in-focus pixel does not bleed over it), p itself included;
 * - foreground: points nearer than p whose circle covers p, with their coverage of p,
 *   sum (A / (pi c_q^2)) over them (A: the area a point of the pattern stands for), as the
 *   layer's opacity;
 * and p = mix(background, foreground, opacity). Circles of confusion as Blender's thin lens:
 * c = coc_scale (1/d - 1/z) (orthographic: coc_scale (z/d - 1)), signed (behind focus > 0).
 * dof_params = (coc_scale, focus distance d, 1: orthographic, max_radius);
 * dof_shape = (blades (0: a disc), rotation, ratio, points). */

/* The smallest circle of confusion a point counts with: half a pixel (a sharp point still
 * covers its own pixel), so 1 / c^2 stays finite in focus. */
#define LUCENT_DOF_MIN_COC 0.5

float dof_coc(float z)
{
  float c = (dof_params.z > 0.5) ? dof_params.x * (z / dof_params.y - 1.0) :
                                   dof_params.x * (1.0 / dof_params.y - 1.0 / z);
  return clamp(c, -dof_params.w, dof_params.w);
}

/* How far `v` (pixels) is in units of the aperture's shape of radius 1: |v| for a disc; over
 * the polygon's radius in v's direction for blades (the ratio squeezes x). */
float shape_distance(vec2 v)
{
  v.x *= dof_shape.z;
  float r = length(v);
  if (dof_shape.x < 3.0 || r == 0.0) {
    return r;
  }
  float sector = 2.0 * LUCENT_PI / dof_shape.x;
  /* Cycles' regular_polygon_sample: corners at rotation + (2k + 1) pi / blades. */
  float a = mod(atan(v.y, v.x) - dof_shape.y + 0.5 * sector, sector) - 0.5 * sector;
  return r * cos(a) / cos(0.5 * sector);
}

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
  float area = LUCENT_PI * dof_params.w * dof_params.w / float(count);
  for (int k = 0; k < count; k++) {
    vec2 o = texelFetch(dof_pattern, ivec2(k, 0), 0).xy * dof_params.w;
    ivec2 q = clamp(p + ivec2(round(o)), ivec2(0), size - 1);
    float zq = texelFetch(frame_depth, q, 0).r;
    float cq = max(abs(dof_coc(zq)), LUCENT_DOF_MIN_COC);
    float reach = shape_distance(vec2(q - p));
    vec4 color = texelFetch(frame_color, q, 0);
    if (zq >= zp) {
      float w = (reach <= min(cq, cp)) ? 1.0 / (cq * cq) : 0.0;
      background += color * w;
      background_weight += w;
    }
    else if (reach <= cq) {
      float w = 1.0 / (cq * cq);
      foreground += color * w;
      foreground_weight += w;
      opacity += area * w / LUCENT_PI;
    }
  }
  vec4 back = background / background_weight;
  vec4 front = (foreground_weight > 0.0) ? foreground / foreground_weight : back;
  out_color = mix(back, front, clamp(opacity, 0.0, 1.0));
}
