// expect: invalid
#version 120
varying vec2 fUV;
float f(float x) { return; }
void main() {
    gl_FragColor = vec4(f(fUV.x));
}
