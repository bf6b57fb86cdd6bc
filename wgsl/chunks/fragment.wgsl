// The fragment set-up the shaders share, in the notation of docs/design.md §4.
#include <surface>
#include <math>

#if !NO_NORMAL
// N: the interpolated world normal, unit again (a variant passing no normal has none).
fn surface_normal(v: Varyings) -> vec3<f32> {
    return safe_normalize(v.worldNormal);
}
#endif

// V: the unit direction from the surface point to the eye.
fn view_direction(v: Varyings) -> vec3<f32> {
    return safe_normalize(frame.worldCam - v.worldPos);
}

// Every shader but Ambient multiplies its colour by the camera's exposure (the assignment's rule).
fn exposed(color: vec3<f32>) -> vec4<f32> {
    return vec4<f32>(frame.exposure * color, 1.0);
}
