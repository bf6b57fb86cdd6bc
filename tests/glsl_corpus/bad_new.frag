// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    vec4 c = new vec4(fUV, 0.0, 1.0);
    gl_FragColor = c;
}
