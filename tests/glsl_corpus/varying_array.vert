// expect: valid
#version 120
uniform mat4 mViewProjection;
uniform mat4 mWorld;
attribute vec3 vPosition;
attribute vec2 vUV;
varying vec2 fUV;
varying float weights[3];
varying vec3 fN;
varying vec3 fPos;

void main() {
    gl_Position = mViewProjection * mWorld * vec4(vPosition, 1.0);
    fUV = vUV;
    fN = vec3(0.0, 0.0, 1.0);
    fPos = vPosition;
    weights[0] = vUV.x;
    weights[1] = vUV.y;
    weights[2] = 0.5;
}
