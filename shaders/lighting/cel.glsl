/* Cel bands (NPR, thesis 5.2; twin: reference/cel.py): a light's diffuse response as a few flat
 * tones. The response's share of its head-on value (the same model with L = N: for Lambert
 * the cosine), shadows included, falls into one of LUCENT_CEL_BANDS equal bands, drawn
 * as the band's tone: 0 for the darkest, 1 for the brightest, equally spaced between. Works
 * for every diffuse model, which is evaluated twice. */

/* Head-on responses below this are black (a model that sends no light at L = N): no share. */
#define LUCENT_CEL_MIN_RESPONSE 1e-20

float cel_tone(float share, float bands)
{
  float band = min(floor(clamp(share, 0.0, 1.0) * bands), bands - 1.0);
  return band / (bands - 1.0);
}

/* The banded response (per unit irradiance) for a response and its head-on value. */
vec3 cel_response(vec3 response, vec3 head_on, float lit)
{
  float peak = max(max(head_on.r, head_on.g), head_on.b);
  if (peak <= LUCENT_CEL_MIN_RESPONSE) {
    return vec3(0.0);
  }
  float share = lit * max(max(response.r, response.g), response.b) / peak;
  return head_on * cel_tone(share, float(LUCENT_CEL_BANDS));
}
