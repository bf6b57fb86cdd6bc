// Ambient: the diffuse colour as is — no lighting, no exposure (the light-marker spheres).
#include <interface>
#include <providers>
#include <surface>

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, vertex_normal(in), vertex_uv(in));
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    return vec4<f32>(getDiffuseColor(varying_uv(v)).rgb, 1.0);
}
