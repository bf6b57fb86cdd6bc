// Mirror reflection of the environment: R = 2(N·V)N − V.
#include <interface>
#include <providers>
#include <fragment>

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
