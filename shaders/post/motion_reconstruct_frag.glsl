/* Motion blur reconstructed from one frame and its motion buffer (McGuire, Hennessy, Bukowski,
 * Osman 2012, "A reconstruction filter for plausible motion blur"; twin: reference/motion.py).
 * Motion m is over the whole shutter; the paper's velocity is its half, v = m / 2, and a point
 * smears over [-v, v] around where the frame drew it. Along the tile neighbourhood's largest
 * motion, LUCENT_MOTION_SAMPLES points Y of the pixel X each add their colour weighed by
 *   f cone(|X-Y|, |v_Y|) + b cone(|X-Y|, |v_X|) + 2 cylinder(|X-Y|, |v_Y|) cylinder(|X-Y|, |v_X|)
 * (f: Y in front of X, b: behind, softly over LUCENT_MOTION_SOFT_DEPTH of X's depth), X itself
 * 1 / |v_X|. motion_params = (the largest |v| in px, 0, 0, 0). */

/* Depth differences, as a share of X's depth, over which "in front" fades to "behind". */
#define LUCENT_MOTION_SOFT_DEPTH 0.02
/* Half-motions below this (pixels) are no blur: the pixel is drawn as it is. */
#define LUCENT_MOTION_MIN_BLUR 0.5

vec2 half_motion(vec2 m)
{
  vec2 v = 0.5 * m;
  float len = length(v);
  return (len > motion_params.x) ? v * (motion_params.x / len) : v;
}

float cone(float d, float v)
{
  return clamp(1.0 - d / max(v, LUCENT_MOTION_MIN_BLUR), 0.0, 1.0);
}

float cylinder(float d, float v)
{
  v = max(v, LUCENT_MOTION_MIN_BLUR); /* smoothstep of an empty interval is undefined */
  return 1.0 - smoothstep(0.95 * v, 1.05 * v, d);
}

float in_front(float z_a, float z_b, float soft)
{
  return clamp(1.0 - (z_a - z_b) / soft, 0.0, 1.0); /* a in front of b: 1 */
}

void main()
{
  ivec2 X = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(frame_color, 0);
  vec4 centre = texelFetch(frame_color, X, 0);
  vec2 vN = half_motion(texelFetch(neighbor_max, X / LUCENT_MOTION_TILE, 0).xy);
  if (length(vN) <= LUCENT_MOTION_MIN_BLUR) {
    out_color = centre;
    return;
  }
  vec4 mX = texelFetch(motion, X, 0);
  float vX = length(half_motion(mX.xy));
  float soft = LUCENT_MOTION_SOFT_DEPTH * mX.z;
  float weight = 1.0 / max(vX, LUCENT_MOTION_MIN_BLUR);
  vec4 sum = centre * weight;
  for (int i = 0; i < LUCENT_MOTION_SAMPLES; i++) {
    if (2 * i + 1 == LUCENT_MOTION_SAMPLES) {
      continue; /* the centre, counted above */
    }
    float t = mix(-1.0, 1.0, (float(i) + 1.0) / (float(LUCENT_MOTION_SAMPLES) + 1.0));
    ivec2 Y = clamp(X + ivec2(round(vN * t)), ivec2(0), size - 1);
    vec4 mY = texelFetch(motion, Y, 0);
    float vY = length(half_motion(mY.xy));
    float d = length(vec2(Y - X));
    float f = in_front(mY.z, mX.z, soft);
    float b = in_front(mX.z, mY.z, soft);
    float alpha = f * cone(d, vY) + b * cone(d, vX) + 2.0 * cylinder(d, vY) * cylinder(d, vX);
    weight += alpha;
    sum += alpha * texelFetch(frame_color, Y, 0);
  }
  out_color = sum / weight;
}
