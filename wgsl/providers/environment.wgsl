@group(2) @binding(BINDING) var tEnvironment: texture_cube<f32>;
// The raw world-space direction, Vulkan cube convention (layers +X −X +Y −Y +Z −Z).
fn getEnvironmentColor(dir: vec3<f32>) -> vec4<f32> {
    return textureSampleLevel(tEnvironment, sLinear, dir, 0.0);
}
