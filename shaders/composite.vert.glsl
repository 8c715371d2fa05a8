// A triangle that covers the viewport, from gl_VertexID alone (no attributes): (-1,-1), (3,-1), (-1,3),
// wound counter-clockwise (front-facing). The scissor keeps it to its pane.
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;
  gl_Position = vec4(p, 0.0, 1.0);
}
