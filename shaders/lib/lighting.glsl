// The Phong illumination model, exactly as the lab writes it:
//   Lf = ρa·La + ρd·Ld·max(−n·l, 0) + ρs·Ls·max(r·e, 0)^s
// n: unit surface normal; l: unit direction the light travels (from the light towards the surface);
// r = reflect(l, n), the mirror direction of l about n; e: unit vector from the surface to the eye.
// Gouraud shading calls it per vertex, Phong shading per fragment: the same function in two stages
// (e from the vertex's position in the one, from the fragment's pixel in the other: lib/eye.glsl).
// Variants: BLINN puts max(n·h, 0)^s with h = (−l + e)/|−l + e| (the half vector between the
// directions towards the light and the eye) in place of max(r·e, 0)^s; TOON quantises the terms.

#include "lib/scene.glsl"

// The products of each term's constants, formed once a frame (src/gl/renderer.ts) rather than once a
// fragment; each is zero where the term is hidden (the lab's Figure 2: one term at a time).
uniform vec3 uAmbient;    // ρa·La
uniform vec3 uDiffuse;    // ρd·Ld
uniform vec3 uSpecular;   // ρs·Ls
uniform float uShininess; // s
uniform float uToonLevels; // N, the number of diffuse levels of the toon variant

// The scalar factors of the three terms: 1, max(−n·l, 0) and the specular lobe.
vec3 phongFactors(vec3 n, vec3 e) {
  vec3 l = uLightDir;
  float diffuse = max(-dot(n, l), 0.0);
#if BLINN
  vec3 h = normalize(-l + e);
  float lobe = pow(max(dot(n, h), 0.0), uShininess);
#else
  vec3 r = reflect(l, n);
  float lobe = pow(max(dot(r, e), 0.0), uShininess);
#endif
  // The highlight only where the light reaches the surface (−n·l > 0): without this, a surface lit
  // from behind would show a highlight at grazing angles.
  float specular = diffuse > 0.0 ? lobe : 0.0;
#if TOON
  // N flat bands: floor(d·N) picks the band, the top band is fully lit, the bottom one unlit
  diffuse = min(floor(diffuse * uToonLevels), uToonLevels - 1.0) / (uToonLevels - 1.0);
  specular = step(0.5, specular);
#endif
  return vec3(1.0, diffuse, specular);
}

// albedo: the surface colour (vertex colour, or white); it tints the ambient and diffuse terms,
// while the highlight keeps the light's colour, as on a plastic surface.
vec3 phongIllumination(vec3 n, vec3 e, vec3 albedo) {
  vec3 f = phongFactors(n, e);
  return (f.x * uAmbient + f.y * uDiffuse) * albedo + f.z * uSpecular;
}
