// The shader interface (docs/design.md §3), shared by every shader: the uniform blocks, generated
// from a4wgpu/shaders/interface.py, and the vertex attributes.
#include <uniforms>
// num_lights(): the light count, a const of the variant (a4wgpu/shaders/interface.py).
#include <light_count>
// Vertex attributes, located in the order of Variant.attributes (a4wgpu/shaders/variants.py).
struct VertexInput {
    @location(0) vPosition: vec4<f32>,     // fed by float32x3: w reads as 1
    @location(1) vNormal: vec3<f32>,
    @location(2) vUV: vec2<f32>,
#if TANGENTS
    @location(3) vTangent: vec4<f32>,      // xyz tangent along +u, w = handedness
#endif
};
