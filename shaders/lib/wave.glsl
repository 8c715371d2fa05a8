// The animation: a travelling wave along the normal (the normals are left as they are, an
// approximation; where a crease angle split a vertex, the callers pass its point's smooth normal,
// aWave, so that its copies move together). Used by the surface and by the normals drawn as lines, so that they move together.
// The including shader declares uTime (seconds) and uWave (amplitude in model radii, speed in
// cycles per second, model radius): the surface declares them in every variant, as it always has.

vec3 waved(vec3 position, vec3 normal) {
  float phase = 6.2831853 * (uWave.y * uTime + 2.0 * position.y / uWave.z);
  return position + normalize(normal) * (uWave.x * uWave.z * sin(phase));
}
