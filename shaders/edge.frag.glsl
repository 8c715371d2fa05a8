uniform vec3 uEdgeColor;

out vec4 fragColor;

void main() {
  fragColor = vec4(uEdgeColor, 1.0);
}
