// Lighting once a pixel, its first pass (src/gl/renderer.ts, drawLitPerPixel): the surface's
// interpolated normal at each pixel, stored for the second pass (pixel-lighting.frag.glsl) in one
// 32-bit texel. The vertex stage is the Phong variant's own (surface.vert.glsl).
#include "lib/varyings.glsl"

in vec3 vNormal;

#include "lib/octahedral.glsl"

layout(location = 0) out highp uint normalOut;

void main() {
  vec3 n = vNormal;
#if TWO_SIDED
  // two-sided lighting: a face seen from behind is lit with its normal turned towards the eye's side
  n = gl_FrontFacing ? n : -n;
#endif
  normalOut = packSnorm2x16(octEncode(n));
}
