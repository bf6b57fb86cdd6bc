// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    fUV = vec2(0.0);
    gl_FragColor = vec4(fUV, 0.0, 1.0);
}
