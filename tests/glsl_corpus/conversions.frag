// expect: valid
#version 120
// Implicit int -> float conversions GLSL 1.20 allows.
varying vec2 fUV;

float half_of(float v) { return v / 2; }
float zero() { return 0; }

void main() {
    int i = 3;
    float a = i;
    float b = a + 1;
    vec3 v = vec3(1, 2, 3) * 2;
    float c = half_of(4) + zero();
    if (b > 2) c += 1;
    gl_FragColor = vec4(v / 6.0 * fUV.x, (a + c) / 10.0);
}
