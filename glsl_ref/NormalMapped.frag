#version 120
// Blinn-Phong with the normal read from the normal map (object space, as the assignment;
// tangent space with the TANGENTS flag).

// RenderCamera and lights input
uniform vec3 worldCam;
uniform float exposure;
uniform int numLights;
uniform vec3 lightPosition[16];
uniform vec3 lightIntensity[16];
uniform vec3 ambientLightIntensity;
uniform float shininess;
uniform mat3 mWorldIT;

varying vec3 worldPos;
varying vec3 worldNormal;
varying vec2 uv;
#ifdef TANGENTS
varying vec4 worldTangent;
#endif

// The Blinn-Phong terms of docs/design.md §4 with the guards of the numerical policy, copied from
// wgsl/chunks/math.wgsl and lighting.wgsl: same constants, same order of operations.
// (GLSL 1.20 has no #include, so each file is self-contained like a student's;
// tests/test_glsl.py checks that every copy of a function is the same text.)
// normalize(v), or the zero vector for the zero vector: divided by its largest component
// first, |v|² neither underflows nor overflows, whatever the scene's units.
vec3 safe_normalize(vec3 v) {
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    vec3 u = v / (m > 0.0 ? m : 1.0);
    return m > 0.0 ? u * inversesqrt(dot(u, u)) : vec3(0.0);
}

const float MIN_LEN2 = 1e-12;       // |L + V|² of unit L, V below this: L = -V, H has no direction

// H = normalize(L + V) of unit L and V, or the zero vector where L = -V to rounding.
vec3 half_vector(vec3 L, vec3 V) {
    vec3 s = L + V;
    float len2 = dot(s, s);
    return len2 > MIN_LEN2 ? s * inversesqrt(len2) : vec3(0.0);
}

const float MIN_R2_REL = 1e-10;     // r² below this × (|P|² + |light|²): d is rounding noise
const float MIN_POW_BASE = 1e-30;   // pow(0, s) is undefined in SPIR-V: clamp the base

struct LightSample {
    vec3 L;             // unit direction to the light
    vec3 irradiance;    // I / r²
};

// A light closer to the point than the rounding of their positions lights nothing there.
LightSample light_sample(int i, vec3 worldPos) {
    vec3 p = lightPosition[i];
    vec3 d = p - worldPos;
    float r2 = dot(d, d);
    bool lit = r2 > MIN_R2_REL * (dot(worldPos, worldPos) + dot(p, p));
    return LightSample(lit ? d * inversesqrt(r2) : vec3(0.0),
                       lit ? lightIntensity[i] / r2 : vec3(0.0));
}

// max(cos, 0)^exponent without pow(0, 0) = NaN; cos above 1 (rounding) counts as 1.
float specular_power(float cos_angle, float exponent) {
    return pow(clamp(cos_angle, MIN_POW_BASE, 1.0), exponent);
}

// Blinn-Phong: Σ (I/r²)(kd·max(N·L,0) + ks·max(N·H,0)^s) + Ia·kd, before exposure.
vec3 blinn_phong(vec3 N, vec3 V, vec3 worldPos, vec3 kd, vec3 ks, float shininess) {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < numLights; i++) {
        LightSample light = light_sample(i, worldPos);
        vec3 H = half_vector(light.L, V);
        vec3 diffuse = kd * max(dot(N, light.L), 0.0);
        vec3 specular = ks * specular_power(dot(N, H), shininess);
        sum += light.irradiance * (diffuse + specular);
    }
    return sum + ambientLightIntensity * kd;
}

void main() {
    vec3 n = 2.0 * getNormalColor(uv).rgb - 1.0;
#ifdef TANGENTS
    // Tangent space: +X along +u, +Y along +v, +Z the interpolated normal.
    vec3 Nv = safe_normalize(worldNormal);
    vec3 T = safe_normalize(worldTangent.xyz - dot(worldTangent.xyz, Nv) * Nv);
    vec3 B = cross(Nv, T) * worldTangent.w;
    vec3 N = safe_normalize(T * n.x + B * n.y + Nv * n.z);
#else
    vec3 N = safe_normalize(mWorldIT * n);
#endif
    vec3 V = safe_normalize(worldCam - worldPos);
    vec3 kd = getDiffuseColor(uv).rgb;
    vec3 ks = getSpecularColor(uv).rgb;
    vec3 color = blinn_phong(N, V, worldPos, kd, ks, shininess);
    gl_FragColor = vec4(exposure * color, 1.0);
}
