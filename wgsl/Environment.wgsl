// The sky box: look the environment up along the viewing ray.
#include <interface>
#include <providers>
#include <fragment>

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, vertex_normal(in), vertex_uv(in));
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    let dir = safe_normalize(v.worldPos - frame.worldCam);
    return exposed(getEnvironmentColor(dir).rgb);
}
