// expect: valid
#version 120
// Tangent-space normal mapping through a matrix varying.
uniform vec3 worldCam;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
varying mat3 mTBN;

void main() {
    vec3 n = 2.0 * texture2D(texNormal, fUV).rgb - 1.0;
    vec3 N = normalize(mTBN * n);
    vec3 V = normalize(worldCam - fPos);
    gl_FragColor = vec4(vec3(max(dot(N, V), 0.0)), 1.0);
}
