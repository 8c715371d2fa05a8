// The surface colour that the ambient and diffuse terms reflect.
vec3 albedoOf(vec3 vertexColor, vec3 n) {
#if COLOR_NORMAL
  return n * 0.5 + 0.5; // the unit normal, mapped from -1..1 to 0..1
#else
  return vertexColor;
#endif
}
