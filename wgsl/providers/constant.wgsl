fn GETTER(uv: vec2<f32>) -> vec4<f32> {
    return material.COLOR;
}
