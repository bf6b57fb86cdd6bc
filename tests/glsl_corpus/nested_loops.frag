// expect: valid
#version 120
// Nested loops over the lights with a function-like macro and a uniform array index.
#define ATTEN(d) (1.0 / max(dot((d), (d)), 1e-4))
uniform vec3 lightPosition[16];
uniform vec3 lightIntensity[16];
uniform int numLights;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

void main() {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < 16; i++) {
        if (i >= numLights) { break; }
        for (int k = 0; k < 2; k++) {
            if (k == 1) continue;
            vec3 d = lightPosition[i] - fPos;
            sum += lightIntensity[i] * ATTEN(d) * max(dot(normalize(fN), normalize(d)), 0.0);
        }
    }
    gl_FragColor = vec4(sum, 1.0);
}
