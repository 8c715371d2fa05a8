#if WIRE
#include "lib/pull.glsl"
#else
#include "lib/attributes.glsl"
#endif
#include "lib/varyings.glsl"

uniform mat4 uModel;
uniform mat4 uModelViewProj; // uViewProj · uModel, formed once a frame (one product a vertex, not two)
uniform mat3 uNormalMatrix; // inverse-transpose of the model matrix: normals stay normal under non-uniform scale (NORMAL_MATRIX)
uniform float uPointSize;
uniform float uTime;        // seconds (a setting, so tests can fix it): see lib/wave.glsl
uniform vec3 uWave;         // amplitude (model radii), speed (cycles per second), model radius

#if NEEDS_WORLD_POS
out vec3 vWorldPos;
#endif
#if NEEDS_NORMAL
out vec3 vNormal;
#endif
#if NEEDS_VERTEX_COLOR
out vec3 vVertexColor;
#endif
#if NEEDS_COLOR
SHADED_COLOR out vec3 vColor;
#endif
#if NEEDS_BACK_COLOR
SHADED_COLOR out vec3 vBackColor;
#endif
#if ALPHA
SHADED_COLOR out float vAlpha; // the file colour's alpha (flat shading: the provoking vertex's, as its colour)
#endif
#if WIRE
out vec3 vBary;
flat out uint vSides;
#endif

#if ANIMATE
#include "lib/wave.glsl"
#endif
#if VERTEX_LIGHTING
#include "lib/lighting.glsl"
#endif
#if VERTEX_LIGHTING || UNLIT
#include "lib/albedo.glsl"
#endif

void main() {
#if WIRE
  vSides = pullVertex(vBary);
#endif
  vec3 position = aPosition;
#if ANIMATE
  position = waved(position, aWave);
#endif
#if VERTEX_LIGHTING || NEEDS_WORLD_POS
  vec4 world = uModel * vec4(position, 1.0); // (only where it is used: e per vertex, the facet's derivatives)
#endif
#if NORMAL_MATRIX
  vec3 n = normalize(uNormalMatrix * aNormal);
#elif VERTEX_LIGHTING || !NEEDS_NORMAL
  vec3 n = normalize(aNormal); // a uniform scale turns no normal (src/shading/variants.ts)
#else
  // as it is: the fragment stage normalises the interpolated normal, and the mesh's normals are
  // unit ones (src/mesh/normals.ts) but for the packing's rounding, which turns no interpolated
  // direction by a visible amount
  vec3 n = aNormal;
#endif
#if VERTEX_LIGHTING
  // the illumination model per vertex; Gouraud interpolates the colour, flat keeps the provoking vertex's
  vec3 e = normalize(uCameraPos - world.xyz);
  vColor = phongIllumination(n, e, albedoOf(aColor.rgb, n));
#if NEEDS_BACK_COLOR
  vBackColor = phongIllumination(-n, e, albedoOf(aColor.rgb, -n)); // the back, lit with the normal turned round
#endif
#elif NEEDS_COLOR
  vColor = albedoOf(aColor.rgb, n); // unlit: the surface colour, no light at all
#endif
#if NEEDS_VERTEX_COLOR
  vVertexColor = aColor.rgb;
#endif
#if ALPHA
  vAlpha = aColor.a;
#endif
#if NEEDS_NORMAL
  vNormal = n;
#endif
#if NEEDS_WORLD_POS
  vWorldPos = world.xyz;
#endif
  gl_PointSize = uPointSize;
  gl_Position = uModelViewProj * vec4(position, 1.0);
}
