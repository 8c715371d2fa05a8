in vec3 vWorldPos;
in vec3 vNormal;
in vec3 vColor;

out vec4 fragColor;

#if !GOURAUD
#include "lib/lighting.glsl"
#endif

void main() {
#if GOURAUD
  vec3 color = vColor;
#else
  // Phong: interpolation shortens the normal between vertices, so normalise it again here.
  vec3 color = phongIllumination(normalize(vNormal), vWorldPos, vColor);
#endif
  fragColor = vec4(color, 1.0);
}
