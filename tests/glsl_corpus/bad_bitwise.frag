// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    int k = 3 & 1;
    gl_FragColor = vec4(fUV, float(k), 1.0);
}
