// Shading-function probes: each entry point evaluates one term of the real
// wgsl/chunks/lighting.wgsl (and math.wgsl) on float32 inputs read from `probe_in` (three vec4
// per probe) and writes one vec4 per probe to `probe_out`.  a4wgpu/diagnostics/probes.py drives it and
// compares with the float64 twins in a4wgpu/backends/numpy/shading.py evaluated on the *same*
// float32 inputs, so the difference is the float32 evaluation error of the term itself.
//
// The whole-equation probes (blinn_phong_one, cook_torrance_one) call the shading functions
// the fragment shaders call, with one light of intensity 1 at the origin (the `frame` uniform
// is filled by the driver) and the surface at worldPos = −L, so that d = L exactly.
#include <interface>
#include <lighting>

@group(0) @binding(8) var<storage, read> probe_in: array<vec4<f32>>;
@group(0) @binding(9) var<storage, read_write> probe_out: array<vec4<f32>>;

fn probe_arg(i: u32, k: u32) -> vec4<f32> {
    return probe_in[3u * i + k];
}

// a = (cos, exponent): max(cos, 0)^exponent as Blinn-Phong evaluates it.
@compute @workgroup_size(64)
fn specular(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let a = probe_arg(i, 0u);
    probe_out[i] = vec4<f32>(specular_power(a.x, a.y), 0.0, 0.0, 0.0);
}

// a = (V·H): Schlick's Fresnel.
@compute @workgroup_size(64)
fn fresnel(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let a = probe_arg(i, 0u);
    probe_out[i] = vec4<f32>(fresnel_schlick(a.x), 0.0, 0.0, 0.0);
}

// a = (N·H, |N×H|², m): Beckmann D.
@compute @workgroup_size(64)
fn beckmann(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let a = probe_arg(i, 0u);
    probe_out[i] = vec4<f32>(beckmann_d(a.x, a.y, a.z), 0.0, 0.0, 0.0);
}

// a = (N·H, N·V, N·L, V·H): the geometric attenuation G.
@compute @workgroup_size(64)
fn geometry(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let a = probe_arg(i, 0u);
    probe_out[i] = vec4<f32>(geometric_attenuation(a.x, a.y, a.z, a.w), 0.0, 0.0, 0.0);
}

// a = (N, shininess), b = V, c = L: blinn_phong with kd = 0, ks = 1 and one unit light, i.e.
// (I/r²)·max(N·H, 0)^s with H from the real safe_normalize(L + V).
@compute @workgroup_size(64)
fn blinn_phong_one(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let a = probe_arg(i, 0u);
    let V = probe_arg(i, 1u).xyz;
    let L = probe_arg(i, 2u).xyz;
    let c = blinn_phong(a.xyz, V, -L, vec3<f32>(0.0), vec3<f32>(1.0), a.w);
    probe_out[i] = vec4<f32>(c, 0.0);
}

// a = (N, roughness), b = V, c = L: cook_torrance with kd = 0, ks = 1 and one unit light, i.e.
// (I/r²)·(N·L)·F·D·G / (π (N·V)(N·L)): the full specular BRDF times the cosine.
@compute @workgroup_size(64)
fn cook_torrance_one(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let a = probe_arg(i, 0u);
    let V = probe_arg(i, 1u).xyz;
    let L = probe_arg(i, 2u).xyz;
    let c = cook_torrance(a.xyz, V, -L, vec3<f32>(0.0), vec3<f32>(1.0), a.w);
    probe_out[i] = vec4<f32>(c, 0.0);
}

// a = N, b = V: the mirror direction R = 2(N·V)N − V of ReflectionMap.
@compute @workgroup_size(64)
fn reflection(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x;
    if (i >= arrayLength(&probe_out)) { return; }
    let N = probe_arg(i, 0u).xyz;
    let V = probe_arg(i, 1u).xyz;
    probe_out[i] = vec4<f32>(reflection_dir(N, V), 0.0);
}
