// expect: invalid
#version 120
uniform float exposure;
varying vec2 fUV;
void main() {
    exposure = 2.0;
    gl_FragColor = vec4(fUV, exposure, 1.0);
}
