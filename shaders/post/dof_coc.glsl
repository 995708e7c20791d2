/* The thin lens's circle of confusion and the aperture's shape, shared by the gathered depth
 * of field's passes (dof_tiles_frag.glsl, dof_gather_frag.glsl; twin reference/dof_gather.py).
 * dof_params = (coc_scale, focus distance d, 1: orthographic, the largest circle allowed);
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

