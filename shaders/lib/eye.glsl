// e, the unit vector from the surface to the eye, for a fragment: the surface point seen at a pixel
// lies on that pixel's ray, so e is the ray's direction reversed, and the pixel alone gives it: no
// position passed from the vertex stage (one vec3 varying fewer, which counts when a million small
// triangles each set up their varyings). uEyeRay (src/camera/orbit.ts, eyeRayMatrix) maps
// (gl_FragCoord.xy, 1) to a vector towards the eye.
uniform mat3 uEyeRay;

vec3 eyeDirection() {
  return normalize(uEyeRay[0] * gl_FragCoord.x + uEyeRay[1] * gl_FragCoord.y + uEyeRay[2]);
}
