// expect: invalid
#version 120
uniform samplerCube cubeMap;
varying vec2 fUV;
void main() {
    gl_FragColor = vec4(fUV, 0.0, 1.0);
}
