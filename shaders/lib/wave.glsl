// The animation: a travelling wave along the normal (the normals are left as they are, an
// approximation). Used by the surface and by the normals drawn as lines, so that they move together.
uniform float uTime; // seconds (a setting, so tests can fix it)
uniform vec3 uWave;  // amplitude (model radii), speed (cycles per second), model radius

vec3 waved(vec3 position, vec3 normal) {
  float phase = 6.2831853 * (uWave.y * uTime + 2.0 * position.y / uWave.z);
  return position + normalize(normal) * (uWave.x * uWave.z * sin(phase));
}
