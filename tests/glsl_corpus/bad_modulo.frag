// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    int k = 7 % 2;
    gl_FragColor = vec4(fUV, float(k), 1.0);
}
