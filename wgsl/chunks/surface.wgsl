// The standard vertex stage: world position, world normal and uv for the fragment stage.

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) worldPos: vec3<f32>,
#if !NO_NORMAL
    @location(1) worldNormal: vec3<f32>,
#endif
#if !NO_UV
    @location(2) uv: vec2<f32>,
#endif
#if TANGENTS
    @location(3) worldTangent: vec4<f32>,
#endif
};

fn surface_varyings(objectPos: vec3<f32>, objectNormal: vec3<f32>, uv: vec2<f32>) -> Varyings {
    var out: Varyings;
    let world = obj.mWorld * vec4<f32>(objectPos, 1.0);
    out.clip = frame.mViewProjection * world;
    out.worldPos = world.xyz;
#if !NO_NORMAL
    out.worldNormal = obj.mWorldIT * objectNormal;
#endif
#if !NO_UV
    out.uv = uv;
#endif
    return out;
}

// The interpolated uv, zero where the variant passes none (NO_UV: no provider reads a texture).
fn varying_uv(v: Varyings) -> vec2<f32> {
#if NO_UV
    return vec2<f32>(0.0);
#else
    return v.uv;
#endif
}
