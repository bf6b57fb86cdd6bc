// expect: valid
#version 120
uniform mat4 mViewProjection;
uniform mat4 mWorld;
uniform mat3 mWorldIT;

attribute vec3 vPosition; // Sem (POSITION 0)
attribute vec3 vNormal;   // Sem (NORMAL 0)
attribute vec2 vUV;       // Sem (TEXCOORD 0)

varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;

void main() {
    vec4 worldPos = mWorld * vec4(vPosition, 1.0);
    gl_Position = mViewProjection * worldPos;
    fPos = worldPos.xyz;
    fN = normalize(mWorldIT * vNormal);
    fUV = vUV;
}
