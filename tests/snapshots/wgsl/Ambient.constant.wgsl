// Ambient: the diffuse colour as is — no lighting, no exposure (the light-marker spheres).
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
};

// The normal and uv attributes, zero where the variant streams none.
fn vertex_normal(in: VertexInput) -> vec3<f32> {
    return vec3<f32>(0.0);
}

fn vertex_uv(in: VertexInput) -> vec2<f32> {
    return vec2<f32>(0.0);
}

fn getDiffuseColor(uv: vec2<f32>) -> vec4<f32> {
    return material.diffuseColor;
}

// The standard vertex stage: world position, world normal and uv for the fragment stage.

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) worldPos: vec3<f32>,
};

fn surface_varyings(objectPos: vec3<f32>, objectNormal: vec3<f32>, uv: vec2<f32>) -> Varyings {
    var out: Varyings;
    let world = obj.mWorld * vec4<f32>(objectPos, 1.0);
    out.clip = frame.mViewProjection * world;
    out.worldPos = world.xyz;
    return out;
}

// The interpolated uv, zero where the variant passes none (NO_UV: no provider reads a texture).
fn varying_uv(v: Varyings) -> vec2<f32> {
    return vec2<f32>(0.0);
}


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, vertex_normal(in), vertex_uv(in));
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    return vec4<f32>(getDiffuseColor(varying_uv(v)).rgb, 1.0);
}
