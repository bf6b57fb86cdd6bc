// expect: valid
// No #version line: GLSL 1.10, which the framework's drivers also took.
varying vec2 fUV;
void main() {
    gl_FragColor = vec4(fUV, 0.0, 1.0);
}
