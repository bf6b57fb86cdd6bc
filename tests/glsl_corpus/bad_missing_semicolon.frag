// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    float a = fUV.x
    gl_FragColor = vec4(a);
}
