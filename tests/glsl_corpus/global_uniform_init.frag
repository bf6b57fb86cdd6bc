// expect: valid
#version 120
// Globals whose initializers read uniforms, varyings and call providers and functions.
uniform vec3 worldCam;
uniform float exposure;
varying vec3 fPos;
varying vec2 fUV;

float twice(float v) { return 2.0 * v; }
vec3 V = normalize(worldCam - fPos);
float e = twice(exposure) * 0.25, f = e + 0.1;
vec4 base = getDiffuseColor(fUV) * getNormalColor(fUV).b;

void main() {
    gl_FragColor = vec4(base.rgb * e * abs(V.z) + vec3(f * 0.0), 1.0);
}
