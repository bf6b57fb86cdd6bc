// Blinn-Phong with the normal read from the normal map (object space, as the assignment; tangent
// space as an option).
#include <interface>
#include <providers>
#include <surface>
#include <phong_fragment>

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    var out = surface_varyings(in.vPosition.xyz, in.vNormal, in.vUV);
#if TANGENTS
    let m = mat3x3<f32>(obj.mWorld[0].xyz, obj.mWorld[1].xyz, obj.mWorld[2].xyz);
    out.worldTangent = vec4<f32>(m * in.vTangent.xyz, in.vTangent.w);
#endif
    return out;
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    let n = 2.0 * getNormalColor(v.uv).rgb - 1.0;
#if TANGENTS
    // Tangent space: +X along +u, +Y along +v, +Z the interpolated normal.
    let Nv = surface_normal(v);
    let T = safe_normalize(v.worldTangent.xyz - dot(v.worldTangent.xyz, Nv) * Nv);
    let B = cross(Nv, T) * v.worldTangent.w;
    let N = safe_normalize(T * n.x + B * n.y + Nv * n.z);
#else
    let N = safe_normalize(obj.mWorldIT * n);
#endif
    return phong_fragment(v, N);
}
