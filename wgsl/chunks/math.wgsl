// Vector helpers shared by all shaders.

const MIN_LEN2: f32 = 1e-12;        // shorter vectors have no direction (e.g. H when L = -V)

// normalize(v), or the zero vector when v has no usable direction (UNGUARDED: normalize(v)).
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let len2 = dot(v, v);
#if UNGUARDED
    return normalize(v);
#else
    return select(vec3<f32>(0.0), v * inverseSqrt(len2), len2 > MIN_LEN2);
#endif
}

// Mirror direction of V about N: R = 2(N·V)N − V (ReflectionMap; probed by a4wgpu probe).
fn reflection_dir(N: vec3<f32>, V: vec3<f32>) -> vec3<f32> {
    return 2.0 * dot(N, V) * N - V;
}
