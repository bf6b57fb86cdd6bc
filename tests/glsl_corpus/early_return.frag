// expect: valid
#version 120
varying vec3 fN;
varying vec2 fUV;
varying mat3 basis;

void main() {
    gl_FragColor = vec4(abs(basis[0]), 1.0);
}
