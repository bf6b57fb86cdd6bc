// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    const float k = fUV.x;
    gl_FragColor = vec4(k);
}
