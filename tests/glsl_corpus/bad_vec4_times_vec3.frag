// expect: invalid
#version 120
varying vec2 fUV;
void main() {
    vec4 kd = getDiffuseColor(fUV);
    vec3 light = vec3(1.0);
    gl_FragColor = kd * light;
}
