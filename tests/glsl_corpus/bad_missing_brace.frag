// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    if (fUV.x > 0.5) {
        gl_FragColor = vec4(1.0);
    else
        gl_FragColor = vec4(0.0);
}
