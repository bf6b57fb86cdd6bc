// expect: valid
#version 120
// Uniforms nothing sets (time, and one of the student's own) read zero.
uniform float time;
uniform vec3 myTint;
uniform float roughness;
varying vec2 fUV;

void main() {
    vec3 c = getDiffuseColor(fUV).rgb * (1.0 + sin(time)) + myTint + vec3(roughness);
    gl_FragColor = vec4(c, 1.0);
}
