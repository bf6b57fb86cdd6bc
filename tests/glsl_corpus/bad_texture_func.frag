// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    gl_FragColor = texture(texDiffuse, fUV);
}
