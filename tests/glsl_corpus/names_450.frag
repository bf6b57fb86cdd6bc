// expect: valid
#version 120
// Identifiers that are keywords in GLSL 450 but plain names in 1.20.
varying vec2 fUV;

float sample(float texture) { return texture * 0.5; }

void main() {
    float buffer = sample(fUV.x);
    float smooth = fUV.y;
    gl_FragColor = vec4(buffer, smooth, 0.0, 1.0);
}
