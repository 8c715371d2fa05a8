// Wireframe without glPolygonMode: every polygon edge is a screen-space quad (two triangles, six
// vertices), so the width is exact in device pixels (1 to 4 CSS px at any devicePixelRatio) and a
// quad of the file shows its four sides, never the triangulation's diagonal. There are no vertex
// attributes: gl_VertexID / 6 is the edge, its two vertex indices and their positions come from
// textures. One plain drawArrays call (instancing is slow under SwiftShader: one draw per instance).

uniform highp usampler2D uEdges;    // RG32UI: the two vertex indices of edge e at texel e
uniform highp sampler2D uPositions; // RGB32F: model-space position of vertex i at texel i
uniform highp sampler2D uNormals;   // RGB32F: the direction the wave moves it (ANIMATE: its normal, or its point's smooth one where a crease angle split it)
uniform mat4 uModelViewProj;
uniform vec2 uViewport; // device pixels
uniform float uWidth;   // device pixels
uniform float uTime;    // the animation's (lib/wave.glsl)
uniform vec3 uWave;

#include "lib/data-texel.glsl"
#include "lib/screen-line.glsl"
#if ANIMATE
#include "lib/wave.glsl"
#endif

// vertex i in model space, where the surface draws it
vec3 fetchPosition(uint i) {
  ivec2 at = dataTexel(int(i));
  vec3 position = texelFetch(uPositions, at, 0).xyz;
#if ANIMATE
  position = waved(position, texelFetch(uNormals, at, 0).xyz);
#endif
  return position;
}

void main() {
  int edge = gl_VertexID / 6;
  uvec2 ab = texelFetch(uEdges, dataTexel(edge), 0).rg;
  vec4 pa = uModelViewProj * vec4(fetchPosition(ab.x), 1.0);
  vec4 pb = uModelViewProj * vec4(fetchPosition(ab.y), 1.0);
  gl_Position = lineCorner(pa, pb, lineQuadCorner(gl_VertexID - edge * 6), uViewport, uWidth);
}
