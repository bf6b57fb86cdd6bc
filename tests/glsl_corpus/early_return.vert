// expect: valid
#version 120
// A vertex main that returns early, with a matrix varying written before it.
uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;
attribute vec3 vPosition;
attribute vec3 vNormal;
attribute vec2 vUV;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
varying mat3 basis;

void main() {
    vec4 w = mWorld * vec4(vPosition, 1.0);
    gl_Position = mViewProjection * w;
    fPos = w.xyz;
    fN = mWorldIT * vNormal;
    fUV = vUV;
    basis = mat3(1.0);
    if (vUV.x > 2.0) return;
    basis[0] = normalize(fN);
}
