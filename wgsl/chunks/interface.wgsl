// The shader interface (docs/design.md §3), shared by every shader: the uniform blocks, generated
// from a4wgpu/shaders/interface.py, and the vertex attributes.
#include <uniforms>
// num_lights(): the light count, a const of the variant (a4wgpu/shaders/interface.py).
#include <light_count>
// Vertex attributes, located in the order of Variant.attributes (a4wgpu/shaders/variants.py).
// NO_NORMAL, NO_UV: a built-in shader that never reads them streams no normal, no uv.
struct VertexInput {
    @location(0) vPosition: vec4<f32>,     // fed by float32x3: w reads as 1
#if !NO_NORMAL
    @location(1) vNormal: vec3<f32>,
#endif
#if !NO_UV
#if NO_NORMAL
    @location(1) vUV: vec2<f32>,
#else
    @location(2) vUV: vec2<f32>,
#endif
#endif
#if TANGENTS
    @location(3) vTangent: vec4<f32>,      // xyz tangent along +u, w = handedness
#endif
};

// The normal and uv attributes, zero where the variant streams none.
fn vertex_normal(in: VertexInput) -> vec3<f32> {
#if NO_NORMAL
    return vec3<f32>(0.0);
#else
    return in.vNormal;
#endif
}

fn vertex_uv(in: VertexInput) -> vec2<f32> {
#if NO_UV
    return vec2<f32>(0.0);
#else
    return in.vUV;
#endif
}
