uniform vec3 uLightDir;   // l, the direction the light travels, world space
uniform vec3 uCameraPos;  // the eye, taken from inverse(view): the last column of the camera's world matrix
