// A unit vector in two numbers (Meyer et al., "On Floating-Point Normal Vectors", 2010): the
// octahedral map, projected onto the octahedron |x|+|y|+|z| = 1, its lower half folded over the
// upper. Stored as two 16-bit signed normalised numbers, it turns a direction by at most about
// 0.0001 radians (a lobe of shininess 1024 moves by well under 1/255).

// the lower half's fold, its own inverse: each point mirrored across the edge of the upper half's
// square, on its own side of both axes
vec2 octFold(vec2 p) {
  return (1.0 - abs(p.yx)) * vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0);
}

vec2 octEncode(vec3 n) {
  vec3 o = n / (abs(n.x) + abs(n.y) + abs(n.z)); // (no normalisation needed: the map is scale-free)
  return o.z >= 0.0 ? o.xy : octFold(o.xy);
}

vec3 octDecode(vec2 p) {
  vec3 v = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  if (v.z < 0.0) v.xy = octFold(v.xy);
  return normalize(v);
}
