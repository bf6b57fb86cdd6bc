// Vector helpers shared by all shaders.  No guard here depends on the scene's units: a vector
// is divided by its largest component before its length is taken, so |v|² neither underflows
// nor overflows, whether the scene is measured in metres or micrometres (docs/stability.md).

const MIN_LEN2: f32 = 1e-12;        // |L + V|² of unit L, V below this: L = −V, H has no direction

// normalize(v), or the zero vector for the zero vector (UNGUARDED: normalize(v)).
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let m = max(max(abs(v.x), abs(v.y)), abs(v.z));
#if UNGUARDED
    let u = v;
    return normalize(u);
#else
    let u = v / select(1.0, m, m > 0.0);
    return select(vec3<f32>(0.0), u * inverseSqrt(dot(u, u)), m > 0.0);
#endif
}

// H = normalize(L + V) of unit L and V, or the zero vector where L = −V to rounding: |L + V|
// lies in [0, 2] whatever the units, so the floor MIN_LEN2 is relative.
fn half_vector(L: vec3<f32>, V: vec3<f32>) -> vec3<f32> {
    let s = L + V;
    let len2 = dot(s, s);
#if UNGUARDED
    return normalize(s);
#else
    return select(vec3<f32>(0.0), s * inverseSqrt(len2), len2 > MIN_LEN2);
#endif
}

// Mirror direction of V about N: R = 2(N·V)N − V (ReflectionMap; probed by a4wgpu probe).
fn reflection_dir(N: vec3<f32>, V: vec3<f32>) -> vec3<f32> {
    return 2.0 * dot(N, V) * N - V;
}
