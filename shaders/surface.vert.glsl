#include "lib/attributes.glsl"

uniform mat4 uModel;
uniform mat4 uViewProj;
uniform mat3 uNormalMatrix; // inverse-transpose of the model matrix: normals stay normal under non-uniform scale
uniform float uPointSize;

out vec3 vWorldPos;
out vec3 vNormal;
out vec3 vColor;

#if GOURAUD
#include "lib/lighting.glsl"
#endif

void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vec3 n = normalize(uNormalMatrix * aNormal);
#if GOURAUD
  // Gouraud: the illumination model per vertex; the rasteriser interpolates the colour.
  vColor = phongIllumination(n, world.xyz, aColor.rgb);
#else
  vColor = aColor.rgb;
#endif
  vNormal = n;
  vWorldPos = world.xyz;
  gl_PointSize = uPointSize;
  gl_Position = uViewProj * world;
}
