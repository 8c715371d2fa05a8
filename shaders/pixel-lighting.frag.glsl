// Lighting once a pixel, its second pass (src/gl/renderer.ts, drawLitPerPixel): the lab's formula,
// the very function the Phong variant runs per fragment (lib/lighting.glsl), at each pixel the first
// pass stored a normal at, with e from the pixel as there (lib/eye.glsl). A pixel with no surface
// keeps the background.
#include "lib/scene.glsl"
#include "lib/eye.glsl"
#include "lib/lighting.glsl"
#include "lib/albedo.glsl"
#include "lib/octahedral.glsl"

uniform highp usampler2D uNormalBuffer;

out vec4 fragColor;

// what the first pass clears to: no pair of 16-bit signed normalised numbers packs to it (-32768)
const uint NO_SURFACE = 0x80008000u;

void main() {
  uint t = texelFetch(uNormalBuffer, ivec2(gl_FragCoord.xy), 0).r;
  if (t == NO_SURFACE) discard;
  vec3 n = octDecode(unpackSnorm2x16(t));
  fragColor = vec4(phongIllumination(n, eyeDirection(), albedoOf(vec3(1.0), n)), 1.0);
}
