// The vertex normals as short lines (a "hedgehog"): vertex v's line starts at its position and runs
// uLength world units along its normal turned by uNormalMatrix, the matrix the surface's normals go
// through (the inverse-transpose, or with normals=naive the model matrix itself, whose lines lean
// over under a non-uniform scale). Screen-space quads from gl_VertexID, as the edges are.

uniform highp sampler2D uPositions; // RGB32F: model-space position of vertex i at texel i
uniform highp sampler2D uNormals;   // RGB32F: its unit normal
uniform mat4 uModel;
uniform mat4 uViewProj;
uniform mat3 uNormalMatrix;
uniform vec2 uViewport; // device pixels
uniform float uWidth;   // device pixels
uniform float uLength;  // world units

#include "lib/data-texel.glsl"
#include "lib/screen-line.glsl"
#if ANIMATE
#include "lib/wave.glsl"
#endif

void main() {
  int v = gl_VertexID / 6;
  vec3 position = texelFetch(uPositions, dataTexel(v), 0).xyz;
  vec3 normal = texelFetch(uNormals, dataTexel(v), 0).xyz;
#if ANIMATE
  position = waved(position, normal); // where the surface's vertex is drawn
#endif
  vec4 base = uModel * vec4(position, 1.0);
  vec3 tip = base.xyz + normalize(uNormalMatrix * normal) * uLength;
  gl_Position = lineCorner(uViewProj * base, uViewProj * vec4(tip, 1.0), lineQuadCorner(gl_VertexID - v * 6), uViewport, uWidth);
}
