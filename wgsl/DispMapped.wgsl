// Displacement mapping: the height map sits in the normal slot; vertices move along the
// object-space normal by height · dispMagnitude; the fragment stage is Blinn-Phong.
//
// DISPLACED_NORMALS (<displacedNormals>true</displacedNormals>, only with a height *texture*):
// the normal of the displaced surface P'(u,v) = P + N·k·h(u,v), k = dispMagnitude, is rebuilt
// here from the height map's gradient instead of keeping the mesh normal N:
//   h_u, h_v  the central differences (h[i+1] − h[i−1]) / (2 texels) of the level-0 texel
//             heights (mean of rgb), one-sided at the map's edges, bilinearly interpolated at uv
//             with the weights of clamp-to-edge linear filtering.  By linearity this equals the
//             difference of two filtered samples at uv ± one texel, but it reads the texels
//             with textureLoad: lavapipe rounds *filtered* unorm8 samples to 8 bits, which
//             would make such a difference wrong by up to a whole texel step.  Exact on a ramp;
//   P'_u = P_u + N·k·h_u,  P'_v = P_v + N·k·h_v   (P_u = vDPdu, P_v = vDPdv: the mesh's own
//             ∂P/∂u, ∂P/∂v with their lengths, resources/uv_frame.py);
//   N' = ± P'_u × P'_v, the sign that makes the undisplaced P_u × P_v agree with N (uv frames
//             may be left- or right-handed), then mWorldIT as for any normal.
// The term k·h·∂N/∂u of ∂P'/∂u is left out: exact on flat surfaces, on curved ones a relative
// slope error of about k·h (0.1 for the planet).  Where P_u × P_v vanishes (P_u ∥ P_v or zero)
// N stays.  The displacement itself is unchanged (the filtered getNormalColor, as the assignment).
#include <interface>
#include <providers>
#include <surface>
#include <phong_fragment>

// Height = mean of the map's rgb (the assignment's rule).
fn height_at(uv: vec2<f32>) -> f32 {
    return dot(getNormalColor(uv).rgb, vec3<f32>(1.0 / 3.0));
}

#if DISPLACED_NORMALS
fn texel_height(texel: vec2<i32>) -> f32 {
    return dot(textureLoad(tNormal, texel, 0).rgb, vec3<f32>(1.0 / 3.0));
}

// ∂h/∂u (axis (1, 0)) or ∂h/∂v (axis (0, 1)) at a texel centre, per unit of uv: the central
// difference over two texels, one-sided at an edge, 0 along a side one texel long.
fn texel_slope(texel: vec2<i32>, axis: vec2<i32>, size: vec2<i32>) -> f32 {
    let hi = min(texel + axis, size - 1);
    let lo = max(texel - axis, vec2<i32>(0));
    let span = dot(hi - lo, axis);
    let per_uv = f32(dot(size, axis)) / f32(max(span, 1));
    return select(0.0, (texel_height(hi) - texel_height(lo)) * per_uv, span > 0);
}

// (h_u, h_v) at uv: texel slopes interpolated with the bilinear weights of clamp-to-edge
// linear filtering (texel coordinate uv·size − ½, clamped to the texel-centre range).
fn height_gradient(uv: vec2<f32>) -> vec2<f32> {
    let size = vec2<i32>(textureDimensions(tNormal, 0));
    let x = clamp(uv * vec2<f32>(size) - 0.5, vec2<f32>(0.0), vec2<f32>(size - 1));
    let t00 = vec2<i32>(floor(x));
    let t11 = min(t00 + 1, size - 1);
    let t10 = vec2<i32>(t11.x, t00.y);
    let t01 = vec2<i32>(t00.x, t11.y);
    let f = x - floor(x);
    var g = vec2<f32>(0.0);
    for (var k = 0; k < 2; k++) {
        let axis = vec2<i32>(1 - k, k);
        let s0 = mix(texel_slope(t00, axis, size), texel_slope(t10, axis, size), f.x);
        let s1 = mix(texel_slope(t01, axis, size), texel_slope(t11, axis, size), f.x);
        g[k] = mix(s0, s1, f.y);
    }
    return g;
}

fn displaced_normal(N: vec3<f32>, uv: vec2<f32>, dPdu: vec3<f32>, dPdv: vec3<f32>) -> vec3<f32> {
    let g = height_gradient(uv) * material.dispMagnitude;
    let base = cross(dPdu, dPdv);
    let n = cross(dPdu + N * g.x, dPdv + N * g.y);
    let oriented = select(n, -n, dot(base, N) < 0.0);
    // P_u and P_v (nearly) parallel or zero: no frame, keep the mesh normal.
    let usable = dot(base, base) > 1e-12 * dot(dPdu, dPdu) * dot(dPdv, dPdv);
    return select(N, oriented, usable && dot(n, n) > 0.0);
}

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let p = in.vPosition.xyz + in.vNormal * height_at(in.vUV) * material.dispMagnitude;
    let n = displaced_normal(in.vNormal, in.vUV, in.vDPdu, in.vDPdv);
    return surface_varyings(p, n, in.vUV);
}
#else
@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let p = in.vPosition.xyz + in.vNormal * height_at(in.vUV) * material.dispMagnitude;
    return surface_varyings(p, in.vNormal, in.vUV);
}
#endif

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    return phong_fragment(v, surface_normal(v));
}
