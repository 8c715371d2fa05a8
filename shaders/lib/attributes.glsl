// Fixed attribute locations (numbers from src/gl/locations.ts), so one VAO serves every variant.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
