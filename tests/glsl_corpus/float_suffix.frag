// expect: valid
#version 120
// Float suffixes and exponents (glslang accepts 1.0f in #version 120).
varying vec2 fUV;

void main() {
    float a = 0.5f + 1e-3 + 2.5E+1 * 0.0 + .25;
    gl_FragColor = vec4(fUV, a, 1.0F);
}
