// The probe's vectors at its point (src/shading/probe.ts): n, −l, and r or h, each a line uLength
// world units long from the point, in its own colour, drawn over everything (screen-space quads
// from gl_VertexID, as the edges are).

uniform vec3 uPoint;     // world space
uniform vec3 uDirs[3];   // unit directions
uniform vec3 uColors[3];
uniform mat4 uViewProj;
uniform vec2 uViewport;  // device pixels
uniform float uWidth;    // device pixels
uniform float uLength;   // world units

flat out vec3 vColor;

#include "lib/screen-line.glsl"

void main() {
  int k = gl_VertexID / 6;
  vec3 tip = uPoint + uDirs[k] * uLength;
  gl_Position = lineCorner(uViewProj * vec4(uPoint, 1.0), uViewProj * vec4(tip, 1.0), lineQuadCorner(gl_VertexID - k * 6), uViewport, uWidth);
  vColor = uColors[k];
}
