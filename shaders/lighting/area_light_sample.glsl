/* Area light i of the frame's lights as a LightSample (the surfaces' shading.glsl and the
 * pixel-centre shadow visibility, shadows/shadow_visibility_frag.glsl, take it alike). Needs
 * guards, lights_data (the light block or table), lights and area_lights. */

/* Area light i's emitter, as pack_lights (addon/core/blocks.py) stores it. */
struct AreaEmitter {
  vec3 center;
  vec3 half_x; /* its local x and y times half its scaled size */
  vec3 half_y;
  vec3 axis; /* the side it lights */
  bool ellipse;
  float area;
};

AreaEmitter area_emitter(int i)
{
  return AreaEmitter(light_position_kind(i).xyz,
                     light_spot_x(i).xyz,
                     light_spot_y(i).xyz,
                     light_axis(i).xyz,
                     light_spot_z(i).x > 0.5,
                     light_spot_z(i).y);
}

/* Light i as a LightSample: L along Phi and the irradiance L_e |Phi|, so that the diffuse
 * closure's cosine, max(N.L, 0), makes it E = L_e Phi.N (exact for Lambert; other diffuse
 * models and the bump terms are taken along Phi). An emitter of area 0 is its centre.
 * `solid_angle` keeps |Phi| for the glossy quadrature (area_light_specular). */
LightSample area_light_sample(int i, vec3 P, vec3 N)
{
  AreaEmitter e = area_emitter(i);
  if (e.area <= 0.0) {
    return light_sample(LIGHT_AREA,
                        e.center,
                        e.axis,
                        0.0,
                        light_intensity(i).rgb,
                        light_shape(i),
                        mat3(1.0),
                        P);
  }
  vec3 phi = area_vector_irradiance(P, N, e.center, e.half_x, e.half_y, e.ellipse);
  LightSample s;
  s.L = safe_normalize(phi);
  s.solid_angle = length(phi);
  /* The block's intensity is on-axis intensity L_e * area. */
  s.irradiance = light_intensity(i).rgb * (s.solid_angle / e.area);
  return s;
}
