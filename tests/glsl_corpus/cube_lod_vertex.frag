// expect: valid
#version 120
varying vec3 envColor;
varying vec2 fUV;
void main() { gl_FragColor = vec4(envColor, 1.0); }
