// Blinn-Phong, the course's reference shader (docs/design.md §4).
// The shader interface (docs/design.md §3), shared by every shader: the uniform blocks, generated
// from a4wgpu/shaders/interface.py, and the vertex attributes.
// Generated from UNIFORM_BLOCKS in a4wgpu/shaders/interface.py: edit them there.

// Per frame: the camera, the exposure and the lights.
struct Frame {
    mView: mat4x4<f32>,
    mProj: mat4x4<f32>,
    mViewProjection: mat4x4<f32>,
    worldCam: vec3<f32>,
    exposure: f32,
    ambientLightIntensity: vec3<f32>,
    numLights: i32,
    lightPosition: array<vec3<f32>, 16>,   // 16-byte stride, as std140
    lightIntensity: array<vec3<f32>, 16>,
};
@group(0) @binding(0) var<uniform> frame: Frame;

// Per object: its world matrix and the normals' matrix.
struct Object {
    mWorld: mat4x4<f32>,
    mWorldIT: mat3x3<f32>,                 // inverse transpose of mWorld's upper 3x3
};
@group(1) @binding(0) var<uniform> obj: Object;

// Per material: constant-colour providers read their colour here; textured ones ignore it.
struct Material {
    diffuseColor: vec4<f32>,
    specularColor: vec4<f32>,
    normalColor: vec4<f32>,
    shininess: f32,
    roughness: f32,
    dispMagnitude: f32,
    normalTextureSize: vec2<f32>,          // normal-slot texture size in texels; 0: none
};
@group(2) @binding(0) var<uniform> material: Material;

// num_lights(): the light count, a const of the variant (a4wgpu/shaders/interface.py).
const NUM_LIGHTS: i32 = 2;  // the scene's point lights (Variant.lights)
fn num_lights() -> i32 { return NUM_LIGHTS; }

// The vertex attributes the variant streams, located in the order of Variant.attributes: a
// struct generated from a4wgpu/shaders/attributes.py.  NO_NORMAL, NO_UV: a built-in shader that
// never reads them streams no normal, no uv.
struct VertexInput {
    @location(0) vPosition: vec4<f32>,  // fed by float32x3: w reads as 1
    @location(1) vNormal: vec3<f32>,
};

// The normal and uv attributes, zero where the variant streams none.
fn vertex_normal(in: VertexInput) -> vec3<f32> {
    return in.vNormal;
}

fn vertex_uv(in: VertexInput) -> vec2<f32> {
    return vec2<f32>(0.0);
}

fn getDiffuseColor(uv: vec2<f32>) -> vec4<f32> {
    return material.diffuseColor;
}

fn getSpecularColor(uv: vec2<f32>) -> vec4<f32> {
    return material.specularColor;
}

// The standard vertex stage: world position, world normal and uv for the fragment stage.

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) worldPos: vec3<f32>,
    @location(1) worldNormal: vec3<f32>,
};

fn surface_varyings(objectPos: vec3<f32>, objectNormal: vec3<f32>, uv: vec2<f32>) -> Varyings {
    var out: Varyings;
    let world = obj.mWorld * vec4<f32>(objectPos, 1.0);
    out.clip = frame.mViewProjection * world;
    out.worldPos = world.xyz;
    out.worldNormal = obj.mWorldIT * objectNormal;
    return out;
}

// The interpolated uv, zero where the variant passes none (NO_UV: no provider reads a texture).
fn varying_uv(v: Varyings) -> vec2<f32> {
    return vec2<f32>(0.0);
}

// The Blinn-Phong fragment stage, shared by Phong, NormalMapped (with the mapped normal) and
// DispMapped: exposure · blinn_phong(N, V, ...) with the material's kd, ks and shininess.
// The fragment set-up the shaders share, in the notation of docs/design.md §4.
// Vector helpers shared by all shaders.  No guard here depends on the scene's units: a vector
// is divided by its largest component before its length is taken, so |v|² neither underflows
// nor overflows, whether the scene is measured in metres or micrometres (docs/stability.md).

const MIN_LEN2: f32 = 1e-12;        // |L + V|² of unit L, V below this: L = −V, H has no direction

// normalize(v), or the zero vector for the zero vector (UNGUARDED: normalize(v)).
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    let u = v / select(1.0, m, m > 0.0);
    return select(vec3<f32>(0.0), u * inverseSqrt(dot(u, u)), m > 0.0);
}

// H = normalize(L + V) of unit L and V, or the zero vector where L = −V to rounding: |L + V|
// lies in [0, 2] whatever the units, so the floor MIN_LEN2 is relative.
fn half_vector(L: vec3<f32>, V: vec3<f32>) -> vec3<f32> {
    let s = L + V;
    let len2 = dot(s, s);
    return select(vec3<f32>(0.0), s * inverseSqrt(len2), len2 > MIN_LEN2);
}

// Mirror direction of V about N: R = 2(N·V)N − V (ReflectionMap; probed by a4wgpu probe).
fn reflection_dir(N: vec3<f32>, V: vec3<f32>) -> vec3<f32> {
    return 2.0 * dot(N, V) * N - V;
}


// N: the interpolated world normal, unit again (a variant passing no normal has none).
fn surface_normal(v: Varyings) -> vec3<f32> {
    return safe_normalize(v.worldNormal);
}

// V: the unit direction from the surface point to the eye.
fn view_direction(v: Varyings) -> vec3<f32> {
    return safe_normalize(frame.worldCam - v.worldPos);
}

// Every shader but Ambient multiplies its colour by the camera's exposure (the assignment's rule).
fn exposed(color: vec3<f32>) -> vec4<f32> {
    return vec4<f32>(frame.exposure * color, 1.0);
}

// Lighting terms of docs/design.md §4, one function per term, with the guards of the numerical
// policy.  The same constants and guards are in glsl_ref/ and a4wgpu/backends/numpy (keep them
// equal).  The UNGUARDED flag compiles the guards out, leaving the bare equations: only
// benchmarks/guards.py sets it, to measure what the guards cost.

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
    let lit = r2 > MIN_R2_REL * (dot(worldPos, worldPos) + dot(p, p));
    let L = select(vec3<f32>(0.0), d * inverseSqrt(r2), lit);
    let irradiance = select(vec3<f32>(0.0), frame.lightIntensity[i] / r2, lit);
    return LightSample(L, irradiance);
}

// max(cos, 0)^exponent without pow(0, 0) = NaN; cos above 1 (rounding) counts as 1.
fn specular_power(cos_angle: f32, exponent: f32) -> f32 {
    return pow(clamp(cos_angle, MIN_POW_BASE, 1.0), exponent);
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
    let x = clamp(1.0 - v_dot_h, 0.0, 1.0);
    let x2 = x * x;
    return F0 + (1.0 - F0) * x2 * x2 * x;
}

// Beckmann without 1/π: exp(−tan²θh/m²) / (m²·cos⁴θh); zero for N·H ≤ 0.
// sin2_h = |N×H|², from the vectors: tan²θh = |N×H|²/(N·H)² keeps its relative precision as
// θh → 0, where (1 − c²)/c² cancels to rounding noise (docs/stability.md).
fn beckmann_d(n_dot_h: f32, sin2_h: f32, m: f32) -> f32 {
    let c = clamp(n_dot_h, MIN_N_DOT_H, 1.0);
    let c2 = c * c;
    let m2 = m * m;
    let tan2 = sin2_h / c2;
    return select(0.0, exp(-tan2 / m2) / (m2 * c2 * c2), n_dot_h > 0.0);
}

// Cook-Torrance geometric attenuation: min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)).
fn geometric_attenuation(n_dot_h: f32, n_dot_v: f32, n_dot_l: f32, v_dot_h: f32) -> f32 {
    let vh = max(v_dot_h, MIN_V_DOT_H);
    return min(1.0, min(2.0 * n_dot_h * n_dot_v / vh, 2.0 * n_dot_h * n_dot_l / vh));
}

// Σ (I/r²)·max(N·L,0)·(kd + ks·F·D·G / (π (N·V)(N·L))) + Ia·kd, before exposure.
fn cook_torrance(N: vec3<f32>, V: vec3<f32>, worldPos: vec3<f32>, kd: vec3<f32>,
                 ks: vec3<f32>, roughness: f32) -> vec3<f32> {
    let m = max(roughness, MIN_ROUGHNESS);
    let n_dot_v = max(dot(N, V), MIN_N_DOT_V);
    var sum = vec3<f32>(0.0);
    for (var i = 0; i < num_lights(); i++) {
        let light = light_sample(i, worldPos);
        let n_dot_l = dot(N, light.L);
        if (n_dot_l <= 0.0) {
            continue;
        }
        let H = half_vector(light.L, V);
        // V·H = ½|L + V| for unit L, V: exact where the dot product cancels (L ≈ −V).
        let n_dot_h = clamp(dot(N, H), 0.0, 1.0);
        let v_dot_h = clamp(0.5 * length(light.L + V), 0.0, 1.0);
        let F = fresnel_schlick(v_dot_h);
        let NxH = cross(N, H);
        let D = beckmann_d(n_dot_h, dot(NxH, NxH), m);
        let G = geometric_attenuation(n_dot_h, n_dot_v, n_dot_l, v_dot_h);
        let specular = F * D * G / (PI * n_dot_v * n_dot_l);
        sum += light.irradiance * n_dot_l * (kd + ks * specular);
    }
    return sum + frame.ambientLightIntensity * kd;
}


fn phong_fragment(v: Varyings, N: vec3<f32>) -> vec4<f32> {
    let kd = getDiffuseColor(varying_uv(v)).rgb;
    let ks = getSpecularColor(varying_uv(v)).rgb;
    return exposed(blinn_phong(N, view_direction(v), v.worldPos, kd, ks, material.shininess));
}


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, in.vNormal, vertex_uv(in));
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    return phong_fragment(v, surface_normal(v));
}
