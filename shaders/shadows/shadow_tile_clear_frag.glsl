/* A tile cleared as a whole map is: no caster, reads lit (shadows.glsl LUCENT_SHADOW_CLEAR). */
void main()
{
  out_distance = LUCENT_SHADOW_CLEAR_VALUE;
}
