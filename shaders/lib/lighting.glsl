// The Phong illumination model, exactly as the lab writes it:
//   Lf = ρa·La + ρd·Ld·max(−n·l, 0) + ρs·Ls·max(r·e, 0)^s
// n: unit surface normal; l: unit direction the light travels (from the light towards the surface);
// r = reflect(l, n), the mirror direction of l about n; e: unit vector from the surface to the eye.
// Gouraud shading calls it per vertex, Phong shading per fragment: the same function in two stages.

uniform float uKa;        // ρa
uniform float uKd;        // ρd
uniform float uKs;        // ρs
uniform vec3 uLa;         // La
uniform vec3 uLd;         // Ld
uniform vec3 uLs;         // Ls
uniform float uShininess; // s
uniform vec3 uLightDir;   // l, world space
uniform vec3 uCameraPos;  // the eye, taken from inverse(view): the last column of the camera's world matrix

// albedo: the surface colour (vertex colour, or white); it tints the ambient and diffuse terms,
// while the highlight keeps the light's colour, as on a plastic surface.
vec3 phongIllumination(vec3 n, vec3 worldPos, vec3 albedo) {
  vec3 l = uLightDir;
  vec3 e = normalize(uCameraPos - worldPos);
  float diffuse = max(-dot(n, l), 0.0);
  vec3 r = reflect(l, n);
  // The highlight only where the light reaches the surface (−n·l > 0): without this, a surface lit
  // from behind would show a highlight at grazing angles.
  float specular = diffuse > 0.0 ? pow(max(dot(r, e), 0.0), uShininess) : 0.0;
  return uKa * uLa * albedo + uKd * uLd * albedo * diffuse + uKs * uLs * specular;
}
