#version 120
// student-style Cook-Torrance vertex shader
uniform mat4 mWorld;
uniform mat3 mWorldIT;
uniform mat4 mViewProjection;

attribute vec3 vPosition; // Sem (POSITION 0)
attribute vec3 vNormal;   // Sem (NORMAL 0)
attribute vec2 vUV;       // Sem (TEXCOORD 0)

varying vec3 fN;
varying vec3 fPos;
varying vec2 fUV;

void main() {
    vec4 wp = mWorld * vec4(vPosition, 1.0);
    fPos = wp.xyz;
    fN = normalize(mWorldIT * vNormal);
    fUV = vUV;
    gl_Position = mViewProjection * wp;
}
