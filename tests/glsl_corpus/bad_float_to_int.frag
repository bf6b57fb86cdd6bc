// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    int i = fUV.x;
    gl_FragColor = vec4(float(i));
}
