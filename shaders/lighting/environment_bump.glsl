/* Environment mapping of the thesis models (thesis 7.1.2): the world's radiance along the
 * mirror direction, perturbed per pixel by the normal-mapped normal (REFLECT), or EMBM's
 * classic form (D3D's bump environment mapping, the DX6 BumpEarth sample): the unperturbed
 * mirror direction's environment-map coordinates offset by the bump's dU/dV times a 2 x 2
 * bump matrix, here a uniform scale; the radiance is world_light.glsl world_radiance_at.
 * Needs guards.glsl and texture_sampling.glsl. Float64 twin:
 * addon/reference/environment_bump.py. */

/* EMBM's lookup coordinates: equirect_uv(R) + scale * slope, `slope` the normal map's
 * tangent-space (x, y) (its dU/dV: the height's negated derivatives along the UV axes). The
 * offset is in the map's coordinates whatever the surface's orientation, as EMBM's is: its
 * error against the per-pixel reflection is docs/SURFACE_DETAIL.md's "EMBM". */
vec2 embm_dudv_uv(vec3 R, vec2 slope, float scale)
{
  return equirect_uv(R) + scale * slope;
}
