// Lighting terms of docs/design.md §4, one function per term, with the guards of the numerical
// policy.  The same constants and guards are in glsl_ref/ and a4wgpu/backends/numpy (keep them
// equal).  The UNGUARDED flag compiles the guards out, leaving the bare equations: only
// benchmarks/guards.py sets it, to measure what the guards cost.
#include <math>

const PI: f32 = 3.141592653589793;
const F0: f32 = 0.04;               // Schlick's normal-incidence reflectance
const MIN_ROUGHNESS: f32 = 1e-3;    // Beckmann m is clamped here: D stays finite in float32
const MIN_N_DOT_V: f32 = 1e-4;      // Cook-Torrance denominator floor (silhouettes)
const MIN_V_DOT_H: f32 = 1e-4;      // G denominator floor
const MIN_N_DOT_H: f32 = 1e-4;      // D's cos^4 stays a normal float
const MIN_R2_REL: f32 = 1e-10;      // r² below this × (|P|² + |light|²): d is rounding noise
const MIN_POW_BASE: f32 = 1e-30;    // pow(0, s) is undefined in SPIR-V: clamp the base

struct LightSample {
    L: vec3<f32>,             // unit direction to the light
    irradiance: vec3<f32>,    // I / r²
};

// A light closer to the point than the rounding of their positions (relative to the positions'
// size, so whatever the units; positions are relative to the eye) has no direction from it:
// it lights nothing there, on every backend (docs/stability.md).
fn light_sample(i: i32, worldPos: vec3<f32>) -> LightSample {
    let p = frame.lightPosition[i];
    let d = p - worldPos;
    let r2 = dot(d, d);
#if UNGUARDED
    let lit = true;
    let L = d * inverseSqrt(r2);
    let irradiance = frame.lightIntensity[i] / r2;
#else
    let lit = r2 > MIN_R2_REL * (dot(worldPos, worldPos) + dot(p, p));
    let L = select(vec3<f32>(0.0), d * inverseSqrt(r2), lit);
    let irradiance = select(vec3<f32>(0.0), frame.lightIntensity[i] / r2, lit);
#endif
    return LightSample(L, irradiance);
}

// max(cos, 0)^exponent without pow(0, 0) = NaN; cos above 1 (rounding) counts as 1.
fn specular_power(cos_angle: f32, exponent: f32) -> f32 {
#if UNGUARDED
    return pow(max(cos_angle, 0.0), exponent);
#else
    return pow(clamp(cos_angle, MIN_POW_BASE, 1.0), exponent);
#endif
}

// Blinn-Phong: Σ (I/r²)(kd·max(N·L,0) + ks·max(N·H,0)^s) + Ia·kd, before exposure.
fn blinn_phong(N: vec3<f32>, V: vec3<f32>, worldPos: vec3<f32>, kd: vec3<f32>, ks: vec3<f32>,
               shininess: f32) -> vec3<f32> {
    var sum = vec3<f32>(0.0);
    for (var i = 0; i < num_lights(); i++) {
        let light = light_sample(i, worldPos);
        let H = half_vector(light.L, V);
        let diffuse = kd * max(dot(N, light.L), 0.0);
        let specular = ks * specular_power(dot(N, H), shininess);
        sum += light.irradiance * (diffuse + specular);
    }
    return sum + frame.ambientLightIntensity * kd;
}

// Schlick: F0 + (1 − F0)(1 − V·H)^5, the base clamped to [0, 1].
fn fresnel_schlick(v_dot_h: f32) -> f32 {
#if UNGUARDED
    let x = 1.0 - v_dot_h;
#else
    let x = clamp(1.0 - v_dot_h, 0.0, 1.0);
#endif
    let x2 = x * x;
    return F0 + (1.0 - F0) * x2 * x2 * x;
}

// Beckmann without 1/π: exp(−tan²θh/m²) / (m²·cos⁴θh); zero for N·H ≤ 0.
// sin2_h = |N×H|², from the vectors: tan²θh = |N×H|²/(N·H)² keeps its relative precision as
// θh → 0, where (1 − c²)/c² cancels to rounding noise (docs/stability.md).
fn beckmann_d(n_dot_h: f32, sin2_h: f32, m: f32) -> f32 {
#if UNGUARDED
    let c = n_dot_h;
#else
    let c = clamp(n_dot_h, MIN_N_DOT_H, 1.0);
#endif
    let c2 = c * c;
    let m2 = m * m;
    let tan2 = sin2_h / c2;
#if UNGUARDED
    return exp(-tan2 / m2) / (m2 * c2 * c2);
#else
    return select(0.0, exp(-tan2 / m2) / (m2 * c2 * c2), n_dot_h > 0.0);
#endif
}

// Cook-Torrance geometric attenuation: min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)).
fn geometric_attenuation(n_dot_h: f32, n_dot_v: f32, n_dot_l: f32, v_dot_h: f32) -> f32 {
#if UNGUARDED
    let vh = v_dot_h;
#else
    let vh = max(v_dot_h, MIN_V_DOT_H);
#endif
    return min(1.0, min(2.0 * n_dot_h * n_dot_v / vh, 2.0 * n_dot_h * n_dot_l / vh));
}

// Σ (I/r²)·max(N·L,0)·(kd + ks·F·D·G / (π (N·V)(N·L))) + Ia·kd, before exposure.
fn cook_torrance(N: vec3<f32>, V: vec3<f32>, worldPos: vec3<f32>, kd: vec3<f32>,
                 ks: vec3<f32>, roughness: f32) -> vec3<f32> {
#if UNGUARDED
    let m = roughness;
    let n_dot_v = dot(N, V);
#else
    let m = max(roughness, MIN_ROUGHNESS);
    let n_dot_v = max(dot(N, V), MIN_N_DOT_V);
#endif
    var sum = vec3<f32>(0.0);
    for (var i = 0; i < num_lights(); i++) {
        let light = light_sample(i, worldPos);
        let n_dot_l = dot(N, light.L);
        if (n_dot_l <= 0.0) {
            continue;
        }
        let H = half_vector(light.L, V);
        // V·H = ½|L + V| for unit L, V: exact where the dot product cancels (L ≈ −V).
#if UNGUARDED
        let n_dot_h = dot(N, H);
        let v_dot_h = 0.5 * length(light.L + V);
#else
        let n_dot_h = clamp(dot(N, H), 0.0, 1.0);
        let v_dot_h = clamp(0.5 * length(light.L + V), 0.0, 1.0);
#endif
        let F = fresnel_schlick(v_dot_h);
        let NxH = cross(N, H);
        let D = beckmann_d(n_dot_h, dot(NxH, NxH), m);
        let G = geometric_attenuation(n_dot_h, n_dot_v, n_dot_l, v_dot_h);
        let specular = F * D * G / (PI * n_dot_v * n_dot_l);
        sum += light.irradiance * n_dot_l * (kd + ks * specular);
    }
    return sum + frame.ambientLightIntensity * kd;
}
