// expect: valid
#version 120
// A student's Cook-Torrance in the framework's style.
#define PI 3.14159265
uniform vec3 lightPosition[16];
uniform vec3 lightIntensity[16];
uniform int numLights;
uniform vec3 ambientLightIntensity;
uniform vec3 worldCam;
uniform float exposure;
uniform float roughness;

varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

float beckmann(float NdotH, float m) {
    float c2 = NdotH * NdotH;
    float t2 = (1.0 - c2) / max(c2, 1e-6);
    return exp(-t2 / (m * m)) / (m * m * c2 * c2 + 1e-6);
}

void main() {
    vec3 N = normalize(fN);
    vec3 V = normalize(worldCam - fPos);
    vec3 kd = getDiffuseColor(fUV).rgb;
    vec3 ks = getSpecularColor(fUV).rgb;
    vec3 sum = vec3(0.0);
    for (int i = 0; i < numLights; i++) {
        vec3 L = normalize(lightPosition[i] - fPos);
        vec3 H = normalize(L + V);
        float NdotL = max(dot(N, L), 0.0);
        float NdotH = max(dot(N, H), 1e-4);
        float NdotV = max(dot(N, V), 1e-4);
        float VdotH = max(dot(V, H), 1e-4);
        float F = 0.04 + 0.96 * pow(1.0 - VdotH, 5.0);
        float D = beckmann(NdotH, max(roughness, 0.01));
        float G = min(1.0, min(2.0 * NdotH * NdotV / VdotH, 2.0 * NdotH * NdotL / VdotH));
        float r2 = max(dot(lightPosition[i] - fPos, lightPosition[i] - fPos), 1e-6);
        sum += lightIntensity[i] / r2 * NdotL * (kd + ks * F * D * G / (PI * NdotV * max(NdotL, 1e-4)));
    }
    gl_FragColor = vec4(exposure * (sum + ambientLightIntensity * kd), 1.0);
}
