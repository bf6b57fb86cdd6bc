#version 120
// The sky box: look the environment up along the viewing ray.

uniform vec3 worldCam;
uniform float exposure;

varying vec3 worldPos;
varying vec3 worldNormal;
varying vec2 uv;

// The vector helper of wgsl/chunks/math.wgsl, copied: same constant, same operations.
// (GLSL 1.20 has no #include, so each file is self-contained like a student's;
// tests/test_glsl.py checks that every copy of a function is the same text.)
// normalize(v), or the zero vector for the zero vector: divided by its largest component
// first, |v|² neither underflows nor overflows, whatever the scene's units.
vec3 safe_normalize(vec3 v) {
    float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    vec3 u = v / (m > 0.0 ? m : 1.0);
    return m > 0.0 ? u * inversesqrt(dot(u, u)) : vec3(0.0);
}

void main() {
    vec3 dir = safe_normalize(worldPos - worldCam);
    gl_FragColor = vec4(exposure * getEnvironmentColor(dir).rgb, 1.0);
}
