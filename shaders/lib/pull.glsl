// Vertex pulling, for the overlay wireframe drawn inside the surface pass (WIRE = 1): a plain
// drawArrays of 3 corners per triangle, no attributes; corner gl_VertexID reads its vertex index,
// then that vertex's position, normal and colour, from textures. Each triangle thus has corners of
// its own, which carry the barycentric coordinates the fragment shader measures edges with.

uniform highp usampler2D uPullIndices; // R32UI: vertex index of corner c
uniform highp sampler2D uPullPositions; // RGB32F
uniform highp sampler2D uPullNormals;   // RGB32F
uniform lowp sampler2D uPullColors;     // RGBA8 (1 white texel when there is no colour source)
uniform highp usampler2D uPullSides;    // R8UI: per triangle, which sides are polygon sides

vec3 aPosition;
vec3 aNormal;
vec4 aColor;

ivec2 pullTexel(int i, ivec2 size) {
  return ivec2(i % size.x, i / size.x);
}

// Fills aPosition, aNormal, aColor for this corner; returns the triangle's side flags.
uint pullVertex(out vec3 bary) {
  int corner = gl_VertexID;
  int v = int(texelFetch(uPullIndices, pullTexel(corner, textureSize(uPullIndices, 0)), 0).r);
  aPosition = texelFetch(uPullPositions, pullTexel(v, textureSize(uPullPositions, 0)), 0).xyz;
  aNormal = texelFetch(uPullNormals, pullTexel(v, textureSize(uPullNormals, 0)), 0).xyz;
#if VERTEX_COLOR
  ivec2 cs = textureSize(uPullColors, 0);
  aColor = texelFetch(uPullColors, pullTexel(cs.x * cs.y == 1 ? 0 : v, cs), 0);
#else
  aColor = vec4(1.0); // no colours: none fetched
#endif
  int k = corner % 3;
  bary = vec3(k == 0, k == 1, k == 2);
  return texelFetch(uPullSides, pullTexel(corner / 3, textureSize(uPullSides, 0)), 0).r;
}
