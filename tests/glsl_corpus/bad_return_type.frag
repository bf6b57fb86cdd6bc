// expect: invalid
#version 120
varying vec2 fUV;
vec3 f() { return fUV; }
void main() {
    gl_FragColor = vec4(f(), 1.0);
}
