// Blinn-Phong, the course's reference shader (docs/design.md §4).
#include <interface>
#include <providers>
#include <surface>
#include <phong_fragment>

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, in.vNormal, vertex_uv(in));
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    return phong_fragment(v, surface_normal(v));
}
