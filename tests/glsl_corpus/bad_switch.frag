// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    int k = 1;
    switch (k) { default: break; }
    gl_FragColor = vec4(fUV, 0.0, 1.0);
}
