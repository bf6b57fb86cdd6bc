#version 120
// student-style Cook-Torrance: ambient added once per light (the classic slip)
uniform vec3 worldCam;
uniform float exposure;
uniform float roughness;
uniform int numLights;
uniform vec3 lightIntensity[16];
uniform vec3 lightPosition[16];
uniform vec3 ambientLightIntensity;

varying vec3 fN;
varying vec3 fPos;
varying vec2 fUV;

void main() {
    vec3 N = normalize(fN);
    vec3 V = normalize(worldCam - fPos);
    vec3 kd = getDiffuseColor(fUV).xyz;
    vec3 ks = getSpecularColor(fUV).xyz;
    float m = max(roughness, 0.001);
    float NdotV = max(dot(N, V), 0.0001);
    vec3 total = vec3(0.0);
    for (int i = 0; i < 16; i++) {
        if (i >= numLights) break;
        vec3 Ld = lightPosition[i] - fPos;
        float r2 = dot(Ld, Ld);
        vec3 L = Ld / sqrt(r2);
        vec3 H = normalize(L + V);
        float NdotL = dot(N, L);
        float NdotH = clamp(dot(N, H), 0.0001, 1.0);
        float VdotH = max(dot(V, H), 0.0001);
        float F = 0.04 + 0.96 * pow(1.0 - VdotH, 5.0);
        float t = (NdotH * NdotH - 1.0) / (NdotH * NdotH * m * m);
        float D = exp(t) / (m * m * pow(NdotH, 4.0));
        float G = min(1.0, min(2.0 * NdotH * NdotV / VdotH, 2.0 * NdotH * NdotL / VdotH));
        vec3 spec = ks * F * D * G / (3.14159265 * NdotV * max(NdotL, 0.0001));
        if (NdotL > 0.0) {
            total += lightIntensity[i] / r2 * NdotL * (kd + spec);
        }
        total += ambientLightIntensity * kd;
    }
    gl_FragColor = vec4(exposure * total, 1.0);
}
