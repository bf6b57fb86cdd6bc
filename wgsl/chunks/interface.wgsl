// The shader interface (docs/design.md §3), shared by every shader: the uniform blocks, generated
// from a4wgpu/shaders/interface.py, and the vertex attributes.
#include <uniforms>
// num_lights(): the light count, a const of the variant (a4wgpu/shaders/interface.py).
#include <light_count>
// The vertex attributes the variant streams, located in the order of Variant.attributes: a
// struct generated from a4wgpu/shaders/attributes.py.  NO_NORMAL, NO_UV: a built-in shader that
// never reads them streams no normal, no uv.
#include <vertex_input>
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
