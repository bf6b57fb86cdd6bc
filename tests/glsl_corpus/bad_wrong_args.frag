// expect: invalid
#version 120
varying vec2 fUV;
float f(float a) { return a; }
void main() {
    gl_FragColor = vec4(f(fUV));
}
