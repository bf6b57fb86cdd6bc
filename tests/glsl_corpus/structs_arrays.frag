// expect: valid
#version 120
// Structs, arrays, const arrays, loops with break and continue.
struct Light {
    vec3 position;
    vec3 color;
};
const int N = 3;
const float weights[3] = float[3](0.2, 0.3, 0.5);
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

vec3 shade(Light l, vec3 p, vec3 n) {
    vec3 L = normalize(l.position - p);
    return l.color * max(dot(n, L), 0.0);
}

void main() {
    Light lights[N];
    lights[0] = Light(vec3(2.0, 2.0, 2.0), vec3(1.0, 0.5, 0.5));
    lights[1] = Light(vec3(-2.0, 1.0, 2.0), vec3(0.5, 1.0, 0.5));
    lights[2] = Light(vec3(0.0, -2.0, 2.0), vec3(0.5, 0.5, 1.0));
    vec3 c = vec3(0.0);
    for (int i = 0; i < N; ++i) {
        if (i == 1 && fUV.x > 0.9) continue;
        c += weights[i] * shade(lights[i], fPos, normalize(fN));
        if (c.r > 10.0) break;
    }
    int k = 0;
    while (k < 2) { c *= 0.99; k++; }
    gl_FragColor = vec4(c, 1.0);
}
