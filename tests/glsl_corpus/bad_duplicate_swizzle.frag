// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    vec4 c = vec4(1.0);
    c.xx = fUV;
    gl_FragColor = c;
}
