// Compute probes of the lighting terms: each entry point evaluates one term of the
// real wgsl/chunks/lighting.wgsl on float32 inputs read from `probe_in` (three vec4 per probe)
// and writes one vec4 per probe to `probe_out`.  a4wgpu/diagnostics/stability.py drives it and compares with
// float64.  The *_legacy functions are the forms lighting.wgsl used before its guards, kept here
// only so the before/after table can be measured in one run.
#include <interface>
#include <lighting>

@group(0) @binding(8) var<storage, read> probe_in: array<vec4<f32>>;
@group(0) @binding(9) var<storage, read_write> probe_out: array<vec4<f32>>;

fn probe(i: u32) -> array<vec4<f32>, 3> {
    return array<vec4<f32>, 3>(probe_in[3u * i], probe_in[3u * i + 1u], probe_in[3u * i + 2u]);
}

// Before the guards: tan²θh = (1 − c²)/c², from the dot product alone.
fn beckmann_d_legacy(n_dot_h: f32, m: f32) -> f32 {
    let c = clamp(n_dot_h, MIN_N_DOT_H, 1.0);
    let c2 = c * c;
    let m2 = m * m;
    let tan2 = (1.0 - c2) / c2;
    return select(0.0, exp(-tan2 / m2) / (m2 * c2 * c2), n_dot_h > 0.0);
}

// Before the guards (and still): the Schlick base from 1 − V·H.
fn fresnel_legacy(V: vec3<f32>, H: vec3<f32>) -> f32 {
    return fresnel_schlick(clamp(dot(V, H), 0.0, 1.0));
}

// The candidate: 1 − V·H as |V − H|²/2 (exact for unit vectors, no cancellation).
fn fresnel_from_difference(V: vec3<f32>, H: vec3<f32>) -> f32 {
    let e = V - H;
    let x = clamp(0.5 * dot(e, e), 0.0, 1.0);
    let x2 = x * x;
    return F0 + (1.0 - F0) * x2 * x2 * x;
}

// a = (N, m), b = (H, _): D as cook_torrance evaluates it now.
@compute @workgroup_size(64)
fn d_chunk(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let p = probe(i);
    let N = p[0].xyz;
    let H = p[1].xyz;
    let NxH = cross(N, H);
    let D = beckmann_d(clamp(dot(N, H), 0.0, 1.0), dot(NxH, NxH), max(p[0].w, MIN_ROUGHNESS));
    probe_out[i] = vec4<f32>(D, 0.0, 0.0, 0.0);
}

@compute @workgroup_size(64)
fn d_legacy(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let p = probe(i);
    let D = beckmann_d_legacy(clamp(dot(p[0].xyz, p[1].xyz), 0.0, 1.0), max(p[0].w, MIN_ROUGHNESS));
    probe_out[i] = vec4<f32>(D, 0.0, 0.0, 0.0);
}

// a = (V, _), b = (H, _): x = F, y = F by the candidate form; z, w = their bases 1 − V·H.
@compute @workgroup_size(64)
fn fresnel(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let p = probe(i);
    let V = p[0].xyz;
    let H = p[1].xyz;
    let e = V - H;
    probe_out[i] = vec4<f32>(fresnel_legacy(V, H), fresnel_from_difference(V, H),
                             1.0 - dot(V, H), 0.5 * dot(e, e));
}

// a = (N, _), b = (V, _), c = (L, _): x = G, y = G/(N·V) (what the specular term divides).
@compute @workgroup_size(64)
fn geometry(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let p = probe(i);
    let N = p[0].xyz;
    let V = p[1].xyz;
    let L = p[2].xyz;
    let H = safe_normalize(L + V);
    let n_dot_v = max(dot(N, V), MIN_N_DOT_V);
    let G = geometric_attenuation(clamp(dot(N, H), 0.0, 1.0), n_dot_v, dot(N, L),
                                  clamp(dot(V, H), 0.0, 1.0));
    probe_out[i] = vec4<f32>(G, G / n_dot_v, 0.0, 0.0);
}

// a = (N, roughness), b = (V, shininess), c = (worldPos, _), with the frame's lights:
// x = Blinn-Phong, y = Cook-Torrance (red channel; kd = ks = 1), z, w = their green channels.
@compute @workgroup_size(64)
fn shade(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let p = probe(i);
    let one = vec3<f32>(1.0);
    let bp = blinn_phong(p[0].xyz, p[1].xyz, p[2].xyz, one, one, p[1].w);
    let ct = cook_torrance(p[0].xyz, p[1].xyz, p[2].xyz, one, one, p[0].w);
    probe_out[i] = vec4<f32>(bp.x, ct.x, bp.y, ct.y);
}
