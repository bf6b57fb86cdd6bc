// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    vec2 q = getSpecularColor(fUV).rgb;
    gl_FragColor = vec4(q, 0.0, 1.0);
}
