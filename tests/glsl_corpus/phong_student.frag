// expect: valid
#version 120
// A student's Blinn-Phong, as handed in: globals read providers, 16 lights, exposure.
uniform vec3 lightPosition[16];
uniform vec3 lightIntensity[16];
uniform int numLights;
uniform vec3 ambientLightIntensity;
uniform vec3 worldCam;
uniform float exposure;
uniform float shininess;

varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

vec4 kd = getDiffuseColor(fUV);
vec4 ks = getSpecularColor(fUV);

void main() {
    vec3 N = normalize(fN);
    vec3 V = normalize(worldCam - fPos);
    vec3 result = vec3(0.0);
    for (int i = 0; i < 16; i++) {
        if (i >= numLights) break;
        vec3 L = lightPosition[i] - fPos;
        float r2 = dot(L, L);
        L = normalize(L);
        vec3 H = normalize(L + V);
        float diff = max(dot(N, L), 0.0);
        float spec = pow(max(dot(N, H), 0.0), shininess);
        result += lightIntensity[i] / r2 * (kd.rgb * diff + ks.rgb * spec);
    }
    result += ambientLightIntensity * kd.rgb;
    gl_FragColor = vec4(result * exposure, 1.0);
}
