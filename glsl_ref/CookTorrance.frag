#version 120
// Cook-Torrance: Lambert diffuse plus a Schlick / Beckmann / Cook-Torrance-G specular lobe.

// RenderCamera and lights input
uniform vec3 worldCam;
uniform float exposure;
uniform int numLights;
uniform vec3 lightPosition[16];
uniform vec3 lightIntensity[16];
uniform vec3 ambientLightIntensity;
uniform float roughness;

varying vec3 worldPos;
varying vec3 worldNormal;
varying vec2 uv;

// The Cook-Torrance terms of docs/design.md §4 with the guards of the numerical policy, copied from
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

const float PI = 3.141592653589793;
const float F0 = 0.04;              // Schlick's normal-incidence reflectance
const float MIN_ROUGHNESS = 1e-3;   // Beckmann m is clamped here: D stays finite in float32
const float MIN_N_DOT_V = 1e-4;     // Cook-Torrance denominator floor (silhouettes)
const float MIN_V_DOT_H = 1e-4;     // G denominator floor
const float MIN_N_DOT_H = 1e-4;     // D's cos^4 stays a normal float
const float MIN_R2_REL = 1e-10;     // r² below this × (|P|² + |light|²): d is rounding noise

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

// Schlick: F0 + (1 − F0)(1 − V·H)^5, the base clamped to [0, 1].
float fresnel_schlick(float v_dot_h) {
    float x = clamp(1.0 - v_dot_h, 0.0, 1.0);
    float x2 = x * x;
    return F0 + (1.0 - F0) * x2 * x2 * x;
}

// Beckmann without 1/π: exp(−tan²θh/m²) / (m²·cos⁴θh); zero for N·H ≤ 0.
// sin2_h = |N×H|², from the vectors: tan²θh = |N×H|²/(N·H)² keeps its relative precision as
// θh → 0, where (1 − c²)/c² cancels to rounding noise (docs/stability.md).
float beckmann_d(float n_dot_h, float sin2_h, float m) {
    float c = clamp(n_dot_h, MIN_N_DOT_H, 1.0);
    float c2 = c * c;
    float m2 = m * m;
    float tan2 = sin2_h / c2;
    return n_dot_h > 0.0 ? exp(-tan2 / m2) / (m2 * c2 * c2) : 0.0;
}

// Cook-Torrance geometric attenuation: min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)).
float geometric_attenuation(float n_dot_h, float n_dot_v, float n_dot_l, float v_dot_h) {
    float vh = max(v_dot_h, MIN_V_DOT_H);
    return min(1.0, min(2.0 * n_dot_h * n_dot_v / vh, 2.0 * n_dot_h * n_dot_l / vh));
}

// Σ (I/r²)·max(N·L,0)·(kd + ks·F·D·G / (π (N·V)(N·L))) + Ia·kd, before exposure.
vec3 cook_torrance(vec3 N, vec3 V, vec3 worldPos, vec3 kd, vec3 ks, float roughness) {
    float m = max(roughness, MIN_ROUGHNESS);
    float n_dot_v = max(dot(N, V), MIN_N_DOT_V);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < numLights; i++) {
        LightSample light = light_sample(i, worldPos);
        float n_dot_l = dot(N, light.L);
        if (n_dot_l <= 0.0) {
            continue;
        }
        vec3 H = half_vector(light.L, V);
        float n_dot_h = clamp(dot(N, H), 0.0, 1.0);
        float v_dot_h = clamp(0.5 * length(light.L + V), 0.0, 1.0);  // = V·H, exact at L ≈ -V
        float F = fresnel_schlick(v_dot_h);
        vec3 NxH = cross(N, H);
        float D = beckmann_d(n_dot_h, dot(NxH, NxH), m);
        float G = geometric_attenuation(n_dot_h, n_dot_v, n_dot_l, v_dot_h);
        float specular = F * D * G / (PI * n_dot_v * n_dot_l);
        sum += light.irradiance * n_dot_l * (kd + ks * specular);
    }
    return sum + ambientLightIntensity * kd;
}

void main() {
    vec3 N = safe_normalize(worldNormal);
    vec3 V = safe_normalize(worldCam - worldPos);
    vec3 kd = getDiffuseColor(uv).rgb;
    vec3 ks = getSpecularColor(uv).rgb;
    vec3 color = cook_torrance(N, V, worldPos, kd, ks, roughness);
    gl_FragColor = vec4(exposure * color, 1.0);
}
