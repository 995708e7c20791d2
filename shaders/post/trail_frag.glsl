/* The thesis's motion blur (7.3.1) for the viewport's animation preview: each redraw is
 * previous_result * alpha + current * (1 - alpha), alpha from the trail's time constant and
 * the scene's frame rate (core/post/trail_pass.py). */
void main()
{
  ivec2 texel = ivec2(gl_FragCoord.xy);
  out_color = mix(texelFetch(current, texel, 0), texelFetch(history, texel, 0), trail_alpha);
}
