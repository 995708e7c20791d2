/* One triangle over the viewport (a tile of an atlas page) at the far plane (depth 1). */
void main()
{
  gl_Position = vec4(corner, 1.0, 1.0);
}
