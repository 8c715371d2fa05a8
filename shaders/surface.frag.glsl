#include "lib/varyings.glsl"

#if NEEDS_WORLD_POS
in vec3 vWorldPos;
#endif
#if NEEDS_NORMAL
in vec3 vNormal;
#endif
#if NEEDS_VERTEX_COLOR
in vec3 vVertexColor;
#endif
#if NEEDS_COLOR
SHADED_COLOR in vec3 vColor;
#endif
#if NEEDS_BACK_COLOR
SHADED_COLOR in vec3 vBackColor;
#endif
#if ALPHA
SHADED_COLOR in float vAlpha;
// depth peeling: the depth of the layer peeled before this one (0 before the first), at this pixel
uniform highp sampler2D uPeelDepth;
#endif
#if WIRE
in vec3 vBary;
flat in uint vSides;
uniform vec3 uEdgeColor;
uniform float uWireHalfWidth; // device pixels
#include "lib/line-nudge.glsl"
#endif

#include "lib/scene.glsl"
#include "lib/eye.glsl"

out vec4 fragColor;

#if FRAGMENT_LIGHTING
#include "lib/lighting.glsl"
#include "lib/albedo.glsl"
#endif

#if FRAGMENT_LIGHTING || DEBUG_NORMAL
// the normal this fragment is shaded with
vec3 fragmentNormal() {
#if FACET
  // the true face normal from screen-space derivatives of the position: no duplicated vertices needed.
  // Screen x cross screen y points at the eye whichever way the face is wound, so for a face wound
  // clockwise on the screen (seen from behind) it is turned round: the normal of the face's winding,
  // the one its vertex normals have, so that the back of a face is lit as in the other shadings
  vec3 n = normalize(cross(dFdx(vWorldPos), dFdy(vWorldPos)));
#if !TWO_SIDED
  // (two-sided lighting would turn it round again, towards the eye: it is that already)
  n = gl_FrontFacing ? n : -n;
#endif
#else
  // interpolation shortens the normal between vertices, so normalise it again here
  vec3 n = normalize(vNormal);
#if TWO_SIDED
  // two-sided lighting: a face seen from behind is lit with its normal turned towards the eye's side
  n = gl_FrontFacing ? n : -n;
#endif
#endif
  return n;
}
#endif

void main() {
#if DEBUG_NORMAL
  fragColor = vec4(fragmentNormal() * 0.5 + 0.5, 1.0);
#elif DEBUG_LIGHT
  fragColor = vec4(-uLightDir * 0.5 + 0.5, 1.0); // l towards the light, as a colour
#elif DEBUG_VIEW
  fragColor = vec4(eyeDirection() * 0.5 + 0.5, 1.0); // e, the one Phong shading uses
#elif NEEDS_BACK_COLOR
  fragColor = vec4(gl_FrontFacing ? vColor : vBackColor, 1.0); // lit per vertex, on both sides
#elif NEEDS_COLOR
  fragColor = vec4(vColor, 1.0); // lit per vertex, or not lit at all
#elif UNLIT
  fragColor = vec4(1.0); // not lit, no colours: white, a constant
#else
  vec3 n = fragmentNormal();
#if NEEDS_VERTEX_COLOR
  vec3 albedo = albedoOf(vVertexColor, n);
#else
  vec3 albedo = albedoOf(vec3(1.0), n);
#endif
  fragColor = vec4(phongIllumination(n, eyeDirection(), albedo), 1.0);
#endif
#if ALPHA
  fragColor.a = vAlpha; // put under the layers in front of it by the renderer (src/gl/renderer.ts)
#endif
#if WIRE
  // The wireframe in the surface pass: the distance to each side in pixels is the barycentric
  // coordinate of the opposite corner over its screen-space gradient. Only polygon sides count
  // (a quad's diagonal is not one); hidden edges are hidden by the surface's own depth test.
  // The coordinates are taken at the pixel moved back by LINE_NUDGE, which puts the line where
  // the quads put theirs; so a distance may be negative (the line moved inside this triangle).
  vec3 gx = dFdx(vBary), gy = dFdy(vBary);
  vec3 px = abs(vBary - LINE_NUDGE.x * gx - LINE_NUDGE.y * gy) / max(sqrt(gx * gx + gy * gy), vec3(1e-8));
  float d = 1e9;
  if ((vSides & 1u) != 0u) d = min(d, px.z); // side corner 0 → 1, opposite corner 2
  if ((vSides & 2u) != 0u) d = min(d, px.x); // side 1 → 2
  if ((vSides & 4u) != 0u) d = min(d, px.y); // side 2 → 0
  if (d < uWireHalfWidth) fragColor = vec4(uEdgeColor, 1.0);
#endif
#if ALPHA
  // depth peeling: this pass draws the nearest surface behind the last layer peeled (last, after
  // every derivative, so that no neighbour of a discarded fragment loses its derivatives)
  if (gl_FragCoord.z <= texelFetch(uPeelDepth, ivec2(gl_FragCoord.xy), 0).r) discard;
#endif
}
