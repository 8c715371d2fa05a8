#include "lib/varyings.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec3 vVertexColor;
SHADED_COLOR in vec3 vColor;

#include "lib/scene.glsl"

out vec4 fragColor;

#if !(GOURAUD || FLAT)
#include "lib/lighting.glsl"
#include "lib/albedo.glsl"
#endif

// the normal this fragment is shaded with
vec3 fragmentNormal() {
#if FACET
  // the true face normal from screen-space derivatives of the position: no duplicated vertices needed
  return normalize(cross(dFdx(vWorldPos), dFdy(vWorldPos)));
#else
  // interpolation shortens the normal between vertices, so normalise it again here
  return normalize(vNormal);
#endif
}

void main() {
#if DEBUG_NORMAL
  fragColor = vec4(fragmentNormal() * 0.5 + 0.5, 1.0);
#elif DEBUG_LIGHT
  fragColor = vec4(-uLightDir * 0.5 + 0.5, 1.0); // l towards the light, as a colour
#elif DEBUG_VIEW
  fragColor = vec4(normalize(uCameraPos - vWorldPos) * 0.5 + 0.5, 1.0); // e, from inverse(view)
#elif GOURAUD || FLAT
  fragColor = vec4(vColor, 1.0);
#else
  vec3 n = fragmentNormal();
  fragColor = vec4(phongIllumination(n, vWorldPos, albedoOf(vVertexColor, n)), 1.0);
#endif
}
