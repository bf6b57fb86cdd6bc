// Mirror reflection of the environment: R = 2(N·V)N − V.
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
fn num_lights() -> i32 { return frame.numLights; }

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

// Linear filter, clamp-to-edge, no mipmaps (as the original framework).
@group(2) @binding(1) var sLinear: sampler;

@group(2) @binding(5) var tEnvironment: texture_cube<f32>;
// The raw world-space direction, Vulkan cube convention (layers +X −X +Y −Y +Z −Z).
fn getEnvironmentColor(dir: vec3<f32>) -> vec4<f32> {
    return textureSampleLevel(tEnvironment, sLinear, dir, 0.0);
}

// The fragment set-up the shaders share, in the notation of docs/design.md §4.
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


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, vertex_normal(in), vertex_uv(in));
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    let N = surface_normal(v);
    let V = view_direction(v);
    let R = reflection_dir(N, V);
    return exposed(getEnvironmentColor(R).rgb);
}
