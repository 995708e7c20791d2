/* The occlusion of world light: GTAO's cosine-weighted visibility of one slice (Jimenez et al.
 * 2016, "Practical Realtime Strategies for Accurate Indirect Occlusion", eq. 10) and the
 * specular occlusion the glossy lobes take from it (Lagarde and de Rousiers 2014). Needs
 * guards.glsl. Float64 twin: addon/reference/occlusion.py. */

/* A slice's cosine-weighted solid angle above its two horizons, the integral over [h1, h2] of
 * cos(theta - n) |sin theta| (h1 <= 0 <= h2: angles from the view direction in the slice, n the
 * projected normal's): a(h1) + a(h2), a(h) = (-cos(2h - n) + cos n + 2h sin n) / 4; 1 for an
 * open slice about n = 0. The caller weighs slices by the projected normal's length. */
float gtao_slice_visibility(float h1, float h2, float n)
{
  float cos_n = cos(n), sin_n = sin(n);
  return 0.25 * (-cos(2.0 * h1 - n) + cos_n + 2.0 * h1 * sin_n) +
         0.25 * (-cos(2.0 * h2 - n) + cos_n + 2.0 * h2 * sin_n);
}

/* A sky map direction's weight in a surface's world light (shaders/world/sky_occlusion_frag.glsl):
 * its share of the world's light (the light of its cell of the sphere) times its cosine to the
 * normal; the visibility is the weighted mean of the directions' lit fractions. */
float sky_direction_weight(vec3 N, vec3 towards_sky, float share)
{
  return share * max(dot(N, towards_sky), 0.0);
}

/* How much of a glossy lobe's world light an ambient visibility `ao` leaves at view cosine
 * NoV and roughness r: clamp((NoV + ao)^(2^(-16 r - 1)) - 1 + ao, 0, 1). The exponent is > 0
 * and the base >= 0, so pow is defined everywhere. */
float specular_occlusion(float NoV, float ao, float roughness)
{
  float base = clamp(NoV, 0.0, 1.0) + clamp(ao, 0.0, 1.0);
  return clamp(pow(base, exp2(-16.0 * roughness - 1.0)) - 1.0 + ao, 0.0, 1.0);
}
