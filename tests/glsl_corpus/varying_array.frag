// expect: valid
#version 120
// An array varying (passed as elements).
varying vec2 fUV;
varying float weights[3];

void main() {
    gl_FragColor = vec4(weights[0], weights[1], weights[2], 1.0);
}
