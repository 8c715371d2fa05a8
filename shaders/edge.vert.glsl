// Wireframe without glPolygonMode: every polygon edge is one instance of a screen-space quad, so the
// width is exact in device pixels (1 to 4 CSS px at any devicePixelRatio) and a quad of the file
// shows its four sides, never the triangulation's diagonal.
layout(location = 3) in uvec2 aEdge; // the two vertex indices of this edge (per instance)

uniform highp sampler2D uPositions; // model-space positions, one RGB32F texel per vertex
uniform mat4 uModel;
uniform mat4 uViewProj;
uniform vec2 uViewport; // device pixels
uniform float uWidth;   // device pixels

vec3 fetchPosition(uint i) {
  int w = textureSize(uPositions, 0).x;
  return texelFetch(uPositions, ivec2(int(i) % w, int(i) / w), 0).xyz;
}

void main() {
  // two triangles over four corners: 0 = (a, left), 1 = (a, right), 2 = (b, left), 3 = (b, right)
  int ids[6] = int[6](0, 1, 2, 2, 1, 3);
  int c = ids[gl_VertexID];
  vec4 pa = uViewProj * uModel * vec4(fetchPosition(aEdge.x), 1.0);
  vec4 pb = uViewProj * uModel * vec4(fetchPosition(aEdge.y), 1.0);
  vec2 sa = pa.xy / pa.w * uViewport * 0.5;
  vec2 sb = pb.xy / pb.w * uViewport * 0.5;
  vec2 d = sb - sa;
  vec2 dir = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
  vec2 across = vec2(-dir.y, dir.x);
  vec4 p = c < 2 ? pa : pb;
  // half a width to each side, and half a width past each end so that edges meet at the corners
  vec2 offset = (across * ((c % 2 == 0) ? -1.0 : 1.0) + dir * (c < 2 ? -1.0 : 1.0)) * (uWidth * 0.5);
  p.xy += offset / (uViewport * 0.5) * p.w;
  gl_Position = p;
}
