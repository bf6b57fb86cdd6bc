// Cook-Torrance: Lambert diffuse plus a Schlick / Beckmann / Cook-Torrance-G specular lobe.
#include <interface>
#include <providers>
#include <fragment>
#include <lighting>

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, in.vNormal, vertex_uv(in));
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    let N = surface_normal(v);
    let V = view_direction(v);
    let kd = getDiffuseColor(varying_uv(v)).rgb;
    let ks = getSpecularColor(varying_uv(v)).rgb;
    return exposed(cook_torrance(N, V, v.worldPos, kd, ks, material.roughness));
}
