/* One triangle covering the viewport; no vertex buffer contents needed beyond its corners. */
void main()
{
  gl_Position = vec4(corner, 0.0, 1.0);
}
