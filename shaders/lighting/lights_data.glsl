/* Light i's data, from wherever the frame keeps it: the light block's arrays (up to
 * UNIFORM_LIGHTS_MAX lights, addon/core/blocks.py pack_lights) or, for more, the light table
 * (LUCENT_LIGHT_TABLE: an RGBA32F texture read by texelFetch, addon/core/light_table.py), with
 * the light grid's cells and lists after the records. Every reader of a light goes through
 * these names, so both keep one lighting code.
 * Float64 twin of the reach: addon/reference/lights.py light_reach_window. */

#ifdef LUCENT_LIGHT_TABLE
/* The k-th texel of the table, row by row. */
vec4 light_table_texel(int k)
{
  return texelFetch(light_table, ivec2(k % LUCENT_LIGHT_TABLE_WIDTH, k / LUCENT_LIGHT_TABLE_WIDTH), 0);
}
/* A record's texels: blocks.py LIGHT_RECORD, then the shadow's two (light_table.py). */
#  define LIGHT_TEXEL(i, m) light_table_texel((i) * LUCENT_LIGHT_RECORD_TEXELS + (m))
#  define light_position_kind(i) LIGHT_TEXEL(i, 0)
#  define light_axis(i) LIGHT_TEXEL(i, 1)
#  define light_intensity(i) LIGHT_TEXEL(i, 2)
#  define light_shape(i) LIGHT_TEXEL(i, 3)
#  define light_spot_x(i) LIGHT_TEXEL(i, 4)
#  define light_spot_y(i) LIGHT_TEXEL(i, 5)
#  define light_spot_z(i) LIGHT_TEXEL(i, 6)
#  define light_shadow_layers(i) LIGHT_TEXEL(i, 7)
#  define light_cascade_far(i) LIGHT_TEXEL(i, 8)
#else
#  define light_position_kind(i) light_block.position_kind[i]
#  define light_axis(i) light_block.axis[i]
#  define light_intensity(i) light_block.intensity[i]
#  define light_shape(i) light_block.shape[i]
#  define light_spot_x(i) light_block.spot_x[i]
#  define light_spot_y(i) light_block.spot_y[i]
#  define light_spot_z(i) light_block.spot_z[i]
#  define light_shadow_layers(i) shadow_block.light_layers[i]
#  define light_cascade_far(i) shadow_block.cascade_far[i]
#endif

/* How much of a light at `light_pos` reaches P: 1 for a light with no reach (reach_sq = 0: a
 * sun, or a frame that culls nothing), else clamp(reach^2 / d^2 - 1, 0, 1), which is 1 up to
 * reach / sqrt(2) and falls to 0 at the reach, where the light would give a white surface
 * facing it the light threshold (addon/core/light_table.py light_reach), so nothing jumps
 * where culling stops. */
float light_reach_window(float reach_sq, vec3 light_pos, vec3 P)
{
  if (reach_sq <= 0.0) {
    return 1.0;
  }
  vec3 d = light_pos - P;
  return clamp(reach_sq / max(dot(d, d), LUCENT_MIN_DIST_SQ) - 1.0, 0.0, 1.0);
}
/* Light i's, its reach squared in intensity.w. */
#define light_window(i, P) light_reach_window(light_intensity(i).w, light_position_kind(i).xyz, P)

#ifdef LUCENT_LIGHT_TABLE
/* The light grid (light_grid.py): cells of a box around what the frame draws, each with the
 * lights whose reach touches it. `first` is the cell's first entry in the lists (four light
 * indices a texel) and `count` its lights; a point outside the box, or a frame without a grid,
 * gets (-1, every light): that loop visits them all, in the same order. */
ivec2 light_grid_range(vec3 P)
{
  int every = int(light_block.ambient_count.w);
  if (light_block.grid_dims.w <= 0.0) {
    return ivec2(-1, every);
  }
  vec3 cell = floor((P - light_block.grid_origin.xyz) * light_block.grid_origin.w);
  vec3 dims = light_block.grid_dims.xyz;
  if (any(lessThan(cell, vec3(0.0))) || any(greaterThanEqual(cell, dims))) {
    return ivec2(-1, every);
  }
  int c = int(cell.x) + int(dims.x) * (int(cell.y) + int(dims.y) * int(cell.z));
  vec4 header = light_table_texel(int(light_block.grid_lists.x) + c);
  return ivec2(int(header.x), int(header.y));
}

/* The grid's j-th list entry. */
int light_grid_entry(int j)
{
  return int(light_table_texel(int(light_block.grid_lists.y) + (j >> 2))[j & 3]);
}

/* What the light threshold culled, at P with normal N (addon/core/light_far_field.py): the
 * ambient cube trilinear between the far field's nodes around P (its faces' beyond its box),
 * the irradiance per channel for N: rgb / S * sum_k N_k^2 E(+-k). */
vec3 light_far_field(vec3 P, vec3 N)
{
  int first = int(light_block.grid_lists.z);
  if (first <= 0) {
    return vec3(0.0);
  }
  vec3 dims = light_block.far_dims.xyz;
  vec3 f = clamp((P - light_block.far_origin.xyz) * light_block.far_origin.w, vec3(0.0), dims - 1.0);
  vec3 base = min(floor(f), max(dims - 2.0, vec3(0.0)));
  vec3 t = f - base;
  vec4 xy = vec4(0.0), z_sum = vec4(0.0);
  vec3 rgb = vec3(0.0);
  for (int k = 0; k < 8; k++) {
    vec3 corner = vec3(float(k & 1), float((k >> 1) & 1), float(k >> 2));
    vec3 c = min(base + corner, dims - 1.0);
    vec3 w3 = mix(1.0 - t, t, corner);
    float w = w3.x * w3.y * w3.z;
    int cell = first + 3 * (int(c.x) + int(dims.x) * (int(c.y) + int(dims.y) * int(c.z)));
    xy += w * light_table_texel(cell);
    z_sum += w * light_table_texel(cell + 1);
    rgb += w * light_table_texel(cell + 2).rgb;
  }
  vec3 n2 = N * N;
  float cube = n2.x * ((N.x >= 0.0) ? xy.x : xy.y) + n2.y * ((N.y >= 0.0) ? xy.z : xy.w) +
               n2.z * ((N.z >= 0.0) ? z_sum.x : z_sum.y);
  return (z_sum.z > 0.0) ? rgb * (cube / z_sum.z) : vec3(0.0);
}
#endif
