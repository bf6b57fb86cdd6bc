// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    uint u = 1u;
    gl_FragColor = vec4(fUV, 0.0, 1.0);
}
