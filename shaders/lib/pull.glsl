// Vertex pulling, for the overlay wireframe drawn inside the surface pass (WIRE = 1): a plain
// drawArrays of 3 corners per triangle. Each corner's one attribute is its vertex index, with its
// place in its triangle and the triangle's polygon sides in the top 5 bits; the vertex's position,
// normal and colour come from textures. Each triangle thus has corners of its own, which carry the barycentric coordinates
// the fragment shader measures edges with.

#include "lib/data-texel.glsl"

layout(location = 3) in uint aCorner;   // vertex index | k << 27 | side flags << 29 (src/gl/pull-buffers.ts)
uniform highp sampler2D uPullPositions; // RGB32F
uniform highp sampler2D uPullNormals;   // RGB32F
uniform lowp sampler2D uPullColors;     // RGBA8 (1 white texel when there is no colour source)
#if ANIMATE
uniform highp sampler2D uPullWave;      // RGB32F: the wave's direction (lib/attributes.glsl's aWave)
vec3 aWave;
#endif

vec3 aPosition;
vec3 aNormal;
vec4 aColor;

// Fills aPosition, aNormal, aColor for this corner; returns the triangle's side flags.
uint pullVertex(out vec3 bary) {
  ivec2 at = dataTexel(int(aCorner & 0x7ffffffu));
  aPosition = texelFetch(uPullPositions, at, 0).xyz;
  aNormal = texelFetch(uPullNormals, at, 0).xyz;
#if ANIMATE
  aWave = texelFetch(uPullWave, at, 0).xyz;
#endif
#if VERTEX_COLOR
  ivec2 cs = textureSize(uPullColors, 0);
  aColor = texelFetch(uPullColors, cs.x * cs.y == 1 ? ivec2(0) : at, 0);
#else
  aColor = vec4(1.0); // no colours: none fetched
#endif
  uint k = (aCorner >> 27) & 3u; // the corner's place in its triangle (not the vertex id modulo 3: see cornerWords)
  bary = vec3(k == 0u, k == 1u, k == 2u);
  return aCorner >> 29;
}
