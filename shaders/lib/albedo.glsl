// The surface colour that the ambient and diffuse terms reflect.
vec3 albedoOf(vec3 vertexColor, vec3 n) {
#if COLOR_NORMAL
  return n * 0.5 + 0.5; // the unit normal, mapped from -1..1 to 0..1
#elif VERTEX_COLOR
  return vertexColor;
#else
  return vec3(1.0); // no colours: white
#endif
}
