// expect: invalid
#version 120
uniform mat4 mViewProjection;
uniform mat4 mWorld;
attribute vec3 vPosition;
varying vec3 fPos;
varying vec3 fN;
varying vec2 fUV;
void main() {
    gl_Position = mViewProjection * mWorld * vPosition;
    fPos = vPosition; fN = vPosition; fUV = vPosition.xy;
}
