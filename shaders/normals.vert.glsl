// The normals as short lines (a "hedgehog"), uLength world units long. Vertex normals: vertex v's
// line starts at its position and runs along its normal turned by uNormalMatrix, the matrix the
// surface's normals go through (the inverse-transpose, or with normals=naive the model matrix
// itself, whose lines lean over under a non-uniform scale). FACES (facet shading, whose normal is
// the face's own): triangle t's line starts at its centre and runs along the cross product of its
// sides in world space, the normal of its winding, which no normal matrix turns. Screen-space quads
// from gl_VertexID, as the edges are.

uniform highp sampler2D uPositions; // RGB32F: model-space position of vertex i at texel i
uniform highp sampler2D uNormals;   // RGB32F: its unit normal (FACES: the direction the wave moves it, see uWaveNormals)
#if FACES
uniform highp usampler2D uTriangles; // RGB32UI: the three vertex indices of triangle t at texel t
#elif ANIMATE
uniform highp sampler2D uWaveNormals; // RGB32F: the direction the wave moves vertex i (its normal, or where a crease angle split it, its point's smooth one)
#endif
uniform mat4 uModel;
uniform mat4 uViewProj;
uniform mat3 uNormalMatrix;
uniform vec2 uViewport; // device pixels
uniform float uWidth;   // device pixels
uniform float uLength;  // world units
uniform float uTime;    // the animation's (lib/wave.glsl)
uniform vec3 uWave;

#include "lib/data-texel.glsl"
#include "lib/screen-line.glsl"
#if ANIMATE
#include "lib/wave.glsl"
#endif

// vertex i in world space, where the surface draws it
vec3 worldVertex(int i) {
  vec3 position = texelFetch(uPositions, dataTexel(i), 0).xyz;
#if ANIMATE && FACES
  position = waved(position, texelFetch(uNormals, dataTexel(i), 0).xyz);
#elif ANIMATE
  position = waved(position, texelFetch(uWaveNormals, dataTexel(i), 0).xyz);
#endif
  return (uModel * vec4(position, 1.0)).xyz;
}

void main() {
  int item = gl_VertexID / 6;
#if FACES
  uvec3 t = texelFetch(uTriangles, dataTexel(item), 0).xyz;
  vec3 a = worldVertex(int(t.x)), b = worldVertex(int(t.y)), c = worldVertex(int(t.z));
  vec3 base = (a + b + c) / 3.0;
  vec3 dir = normalize(cross(b - a, c - a));
#else
  vec3 base = worldVertex(item);
  vec3 dir = normalize(uNormalMatrix * texelFetch(uNormals, dataTexel(item), 0).xyz);
#endif
  vec3 tip = base + dir * uLength;
  gl_Position = lineCorner(uViewProj * vec4(base, 1.0), uViewProj * vec4(tip, 1.0), lineQuadCorner(gl_VertexID - item * 6), uViewport, uWidth);
}
