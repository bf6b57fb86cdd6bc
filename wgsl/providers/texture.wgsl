@group(2) @binding(BINDING) var TEXTURE: texture_2d<f32>;
// Explicit level 0: there are no mipmaps, so this is what implicit sampling would pick, and it
// is valid in the vertex stage and in non-uniform control flow.
fn GETTER(uv: vec2<f32>) -> vec4<f32> {
    return textureSampleLevel(TEXTURE, sLinear, uv, 0.0);
}
