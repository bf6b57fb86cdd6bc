// The Blinn-Phong fragment stage, shared by Phong, NormalMapped (with the mapped normal) and
// DispMapped: exposure · blinn_phong(N, V, ...) with the material's kd, ks and shininess.
#include <fragment>
#include <lighting>

fn phong_fragment(v: Varyings, N: vec3<f32>) -> vec4<f32> {
    let kd = getDiffuseColor(varying_uv(v)).rgb;
    let ks = getSpecularColor(varying_uv(v)).rgb;
    return exposed(blinn_phong(N, view_direction(v), v.worldPos, kd, ks, material.shininess));
}
