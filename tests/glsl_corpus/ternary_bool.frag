// expect: valid
#version 120
// Booleans, bvec, any/all, comparisons, ternaries, do-while.
varying vec2 fUV;

void main() {
    bvec2 big = greaterThan(fUV, vec2(0.5));
    bool both = all(big);
    float v = any(big) ? (both ? 1.0 : 0.5) : 0.0;
    int n = 0;
    do { n++; } while (n < 3 && !both);
    gl_FragColor = vec4(v, float(n) / 3.0, both ? 1.0 : 0.0, 1.0);
}
