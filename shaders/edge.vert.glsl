// Wireframe without glPolygonMode: every polygon edge is a screen-space quad (two triangles, six
// vertices), so the width is exact in device pixels (1 to 4 CSS px at any devicePixelRatio) and a
// quad of the file shows its four sides, never the triangulation's diagonal. There are no vertex
// attributes: gl_VertexID / 6 is the edge, its two vertex indices and their positions come from
// textures. One plain drawArrays call (instancing is slow under SwiftShader: one draw per instance).

uniform highp usampler2D uEdges;    // RG32UI: the two vertex indices of edge e at texel e
uniform highp sampler2D uPositions; // RGB32F: model-space position of vertex i at texel i
uniform mat4 uModelViewProj;
uniform vec2 uViewport; // device pixels
uniform float uWidth;   // device pixels

#include "lib/data-texel.glsl"
#include "lib/screen-line.glsl"

vec3 fetchPosition(uint i) {
  return texelFetch(uPositions, dataTexel(int(i)), 0).xyz;
}

void main() {
  int edge = gl_VertexID / 6;
  uvec2 ab = texelFetch(uEdges, dataTexel(edge), 0).rg;
  vec4 pa = uModelViewProj * vec4(fetchPosition(ab.x), 1.0);
  vec4 pb = uModelViewProj * vec4(fetchPosition(ab.y), 1.0);
  gl_Position = lineCorner(pa, pb, lineQuadCorner(gl_VertexID - edge * 6), uViewport, uWidth);
}
