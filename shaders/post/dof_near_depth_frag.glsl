/* The gathered depth of field's depth (twin: reference/dof_gather.py near_depth): the nearest
 * of each pixel's 3 x 3 camera depths. The colour is anti-aliased and the depth is not: a
 * pixel on a nearer object's edge takes that object's depth, so its light does not spread as
 * the far background's (rings round in-focus objects, measured 0.87 -> 0.78 % on
 * devkit/dof_scene.py). */
void main()
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  float nearest = texelFetch(source, p, 0).r;
  for (int y = -1; y <= 1; y++) {
    for (int x = -1; x <= 1; x++) {
      nearest = min(nearest, fetch_clamped(source, p + ivec2(x, y)).r);
    }
  }
  out_depth = nearest;
}
