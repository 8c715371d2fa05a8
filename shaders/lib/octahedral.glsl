// A unit vector in two numbers (Meyer et al., "On Floating-Point Normal Vectors", 2010): the
// octahedral map, projected onto the octahedron |x|+|y|+|z| = 1, its lower half folded over the
// upper. Stored as two 16-bit signed normalised numbers, it turns a direction by at most about
// 0.0001 radians (a lobe of shininess 1024 moves by well under 1/255).
vec2 octEncode(vec3 n) {
  vec3 o = n / (abs(n.x) + abs(n.y) + abs(n.z)); // (no normalisation needed: the map is scale-free)
  vec2 signs = vec2(o.x >= 0.0 ? 1.0 : -1.0, o.y >= 0.0 ? 1.0 : -1.0);
  return o.z >= 0.0 ? o.xy : (1.0 - abs(o.yx)) * signs;
}

vec3 octDecode(vec2 p) {
  vec3 v = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  if (v.z < 0.0) v.xy = (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
  return normalize(v);
}
