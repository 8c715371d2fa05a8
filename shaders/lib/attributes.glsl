// Fixed attribute locations (numbers from src/gl/locations.ts), so one VAO serves every variant.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
#if ANIMATE
layout(location = 4) in vec3 aWave; // the direction the wave moves the vertex (lib/wave.glsl): its normal, or where a crease angle split it, its point's smooth one
#endif
